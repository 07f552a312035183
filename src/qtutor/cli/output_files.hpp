#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace qtutor::cli {

// The files of one run, written whole or not at all: each file goes first into
// a staging folder inside the output folder, and only commit() moves them into
// place (a rename each). Without `force`, existing files are never replaced.
// A run that fails before commit() leaves the output folder as it was.
class OutputFiles {
public:
    // Throws qtutor::Error when the folder cannot be created.
    OutputFiles(std::filesystem::path root, bool force);
    ~OutputFiles();
    OutputFiles(const OutputFiles&) = delete;
    OutputFiles& operator=(const OutputFiles&) = delete;

    // Throws qtutor::Error naming the first of these (relative) files that
    // exists already, unless force is set. Call it before the work starts.
    void refuse_existing(const std::vector<std::filesystem::path>& relative_paths) const;

    // Writes the text to the staged file at the relative path; returns its staged path.
    std::filesystem::path write(const std::filesystem::path& relative_path, std::string_view text);
    // The staged path a relative file would have (for tools that write it themselves).
    std::filesystem::path staged_path(const std::filesystem::path& relative_path);
    // Records a file a tool wrote at staged_path(relative_path).
    void adopt(const std::filesystem::path& relative_path);

    // Moves every staged file into place; throws qtutor::Error on conflicts
    // (without force) before moving anything.
    void commit();

    const std::filesystem::path& root() const { return m_root; }

private:
    std::filesystem::path m_root;
    std::filesystem::path m_staging;
    bool m_force;
    // The staged files as generic path strings: a roster stages a dozen files a
    // student, and a string is a tenth of a std::filesystem::path's memory.
    std::vector<std::string> m_files;
};

} // namespace qtutor::cli
