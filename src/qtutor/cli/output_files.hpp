#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <utility>
#include <string>
#include <string_view>
#include <vector>

#include "qtutor/core/base/errors.hpp"

namespace qtutor::cli {

// The files of one run in one folder, written whole or not at all. The folder
// is locked for the run (a second run into it refuses); each file goes first
// into a staging folder inside it, and commit() moves them into place under a
// journal, so that a failure or a kill at any moment leaves the folder's old
// files or the new ones, never a mix: a failing commit rolls itself back, and
// the next run rolls back (or finishes) what a killed one left. Only regular
// files are ever replaced (with `force`), and never through a symlink.
// doc/ARCHITECTURE.md ("Output files") describes the journal.
class OutputFiles {
public:
    // `files`: the files named, beside whatever the folder holds. `set`: a
    // sheet's set, recorded in the folder's manifest (.qtutor-set), which a
    // forced run replaces whole (files of the old set it does not write go too).
    enum class Kind { files, set };

    // Creates the folder when missing, locks it and tidies what an interrupted
    // run left (a note on `notes` says so). Throws qtutor::Error when the
    // folder cannot be made, or another run holds it.
    OutputFiles(std::filesystem::path root, bool force, Kind kind = Kind::files);
    ~OutputFiles();
    OutputFiles(const OutputFiles&) = delete;
    OutputFiles& operator=(const OutputFiles&) = delete;

    // Throws qtutor::Error naming the first of these (relative) files that may
    // not be written: one that exists (unless force), one that is not a regular
    // file, one with a symlink or a non-folder on its way. Call it before the work.
    void refuse_existing(const std::vector<std::filesystem::path>& relative_paths) const;

    // Writes the text to the staged file at the relative path; returns its staged path.
    std::filesystem::path write(const std::filesystem::path& relative_path, std::string_view text);
    // The staged path a relative file would have (for tools that write it themselves).
    std::filesystem::path staged_path(const std::filesystem::path& relative_path);
    // Records a file a tool wrote at staged_path(relative_path).
    void adopt(const std::filesystem::path& relative_path);

    // Moves every staged file into place, all or none: throws qtutor::Error
    // (naming the file and the cause) after putting back what it moved.
    void commit();
    // Puts back what commit() replaced, while this object lives (a run writing
    // into several folders undoes the earlier folders when a later one fails).
    void undo() noexcept;

    // An input of the run (a roster, an answers file): a target that is this
    // file (same device and inode) is refused, even with force.
    void protect_input(const std::filesystem::path& input);

    const std::filesystem::path& root() const { return m_root; }

    // Test seam: called before every step of a commit with its name ("journal",
    // "folder", "backup", "move", "remove", "done") and the file; throwing
    // fails that step. Null in normal runs.
    static std::function<void(std::string_view step, const std::filesystem::path& file)> fault_for_tests;

private:
    void check_target(const std::filesystem::path& relative, bool replaceable) const;
    const std::filesystem::path& staging();

    std::filesystem::path m_root;
    bool m_force;
    Kind m_kind;
    int m_lock = -1;           // the folder, flock'ed for the run
    bool m_made_root = false;  // removed again when nothing was committed
    bool m_committed = false;
    std::filesystem::path m_staging; // made at the first file
    // The staged files as generic path strings: a roster stages a dozen files a
    // student, and a string is a tenth of a std::filesystem::path's memory.
    std::vector<std::string> m_files;
    std::vector<std::pair<std::uintmax_t, std::uintmax_t>> m_inputs; // device, inode
};

// A run stopped by SIGINT, SIGTERM or SIGHUP after tidying up; exits 128 + signal.
class Interrupted : public Error {
public:
    Interrupted(int signal, const std::string& what) : Error(what), m_signal(signal) {}
    int signal() const { return m_signal; }

private:
    int m_signal;
};

// Throws qtutor::Error when two of the named paths are one file (the same
// device and inode, or the same path once resolved), before anything is
// written: an output over an input or over another output. Empty paths (standard
// output) are skipped. Each pair is (what, path), e.g. ("--out", "grades.csv").
void refuse_same_files(const std::vector<std::pair<std::string, std::filesystem::path>>& paths);

// The signal (SIGINT, SIGTERM, SIGHUP) that asked a run with staged files to
// stop, or 0. While OutputFiles hold a staging folder, the first such signal
// only sets this and the run stops at its next file, cleaning up; a second one ends it at once.
int pending_interrupt();

} // namespace qtutor::cli
