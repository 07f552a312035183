#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace qtutor {

// A file written a piece at a time, so that the JSON key and the Moodle bank
// of a roster of any size are never held whole.
class StreamedFile {
public:
    virtual ~StreamedFile() = default;
    // Where the bytes go; written by one thread at a time, not always the one that opened it.
    virtual std::ostream& stream() = 0;
    // Ends the file. Throws qtutor::Error when it could not be written whole.
    virtual void close() = 0;
};

// Where a sheet job puts its files (its seam to the outside world): the CLI
// stages them in the output folder, tests and the browser keep them in memory.
// Paths are relative to the sheet's folder. The job calls a sink from the
// thread that runs it only.
class SheetSink {
public:
    virtual ~SheetSink() = default;
    // Before any work, the files the job will write: each variant's, then the
    // class's. Throws to refuse them (one exists and may not be replaced).
    virtual void reserve(const std::vector<std::filesystem::path>& files) = 0;
    // Puts the bytes of a whole file at the path.
    virtual void write(const std::filesystem::path& file, std::string_view bytes) = 0;
    // Opens a file that is written a piece at a time.
    virtual std::unique_ptr<StreamedFile> open(const std::filesystem::path& file) = 0;
};

// A sink that keeps every file in memory: tests, and builds without a disk.
class MemorySheetSink final : public SheetSink {
public:
    void reserve(const std::vector<std::filesystem::path>& files) override;
    void write(const std::filesystem::path& file, std::string_view bytes) override;
    std::unique_ptr<StreamedFile> open(const std::filesystem::path& file) override;

    // The files written, by generic path ("s1/worksheet.md"); a streamed file once closed.
    const std::map<std::string, std::string>& files() const { return m_files; }
    // The paths reserve() was given, in order.
    const std::vector<std::string>& reserved() const { return m_reserved; }

private:
    std::map<std::string, std::string> m_files;
    std::vector<std::string> m_reserved;
};

} // namespace qtutor
