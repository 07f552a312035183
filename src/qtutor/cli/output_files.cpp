#include "qtutor/cli/output_files.hpp"

#include <algorithm>
#include <csignal>
#include <cerrno>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace qtutor::cli {

namespace fs = std::filesystem;

std::function<void(std::string_view, const fs::path&)> OutputFiles::fault_for_tests;

namespace {

constexpr std::string_view staging_prefix = ".qtutor-staging-";
constexpr std::string_view manifest_name = ".qtutor-set";
constexpr std::string_view manifest_header = "qtutor set 1";
constexpr std::string_view journal_header = "qtutor journal 1";

// ---- Signals: the first asks the run to stop at its next file, a second ends it.

volatile std::sig_atomic_t g_interrupt = 0;
int g_guards = 0; // OutputFiles holding a staging folder, on the main thread
constexpr int stop_signals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction g_previous[3];

extern "C" void on_stop_signal(int signal) {
    if (g_interrupt != 0) { // asked twice: end now; the next run tidies the staging folder
        ::signal(signal, SIG_DFL);
        ::raise(signal);
        return;
    }
    g_interrupt = signal;
}

void install_stop_handlers() {
    if (g_guards++ > 0) return;
    g_interrupt = 0;
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    for (int i = 0; i < 3; ++i) sigaction(stop_signals[i], &action, &g_previous[i]);
}

void restore_stop_handlers() {
    if (--g_guards > 0) return;
    for (int i = 0; i < 3; ++i) sigaction(stop_signals[i], &g_previous[i], nullptr);
}

std::string signal_name(int signal) {
    switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return fmt::format("signal {}", signal);
    }
}

void stop_if_asked(const fs::path& root) {
    if (const int signal = g_interrupt; signal != 0) {
        throw Interrupted(signal, fmt::format("stopped by {}: {} is as it was", signal_name(signal), root.string()));
    }
}

// ---- Files, never followed through symlinks.

bool exists_here(const fs::path& path) {
    std::error_code ec;
    return fs::symlink_status(path, ec).type() != fs::file_type::not_found && !ec;
}

std::string kind_of(fs::file_type type) {
    switch (type) {
    case fs::file_type::symlink: return "a symlink";
    case fs::file_type::directory: return "a folder";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    case fs::file_type::block:
    case fs::file_type::character: return "a device";
    case fs::file_type::regular: return "a file";
    default: return "not a regular file";
    }
}

// A path relative to the folder that stays inside it: no root, no "." or "..".
bool stays_inside(const fs::path& relative) {
    if (relative.empty() || !relative.is_relative() || relative.has_root_name()) return false;
    return std::none_of(relative.begin(), relative.end(),
                        [](const fs::path& part) { return part.empty() || part == "." || part == ".."; });
}

void rename_or_throw(const fs::path& from, const fs::path& to, const fs::path& shown) {
    std::error_code ec;
    fs::rename(from, to, ec);
    if (ec) throw Error(fmt::format("cannot move {} into place: {}", shown.string(), ec.message()));
}

void fault(std::string_view step, const fs::path& file) {
    if (OutputFiles::fault_for_tests) OutputFiles::fault_for_tests(step, file);
}

// ---- The journal: what a commit creates (D), moves in (F) and takes away (R).

struct Journal {
    std::vector<std::string> folders; // shallow first
    std::vector<std::string> files;
    std::vector<std::string> removed;
};

std::string journal_text(const Journal& journal) {
    std::string text(journal_header);
    text += '\n';
    for (const auto& d : journal.folders) text += "D " + d + '\n';
    for (const auto& f : journal.files) text += "F " + f + '\n';
    for (const auto& r : journal.removed) text += "R " + r + '\n';
    return text;
}

std::optional<Journal> read_journal(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    if (!std::getline(in, line) || line != journal_header) return std::nullopt;
    Journal journal;
    while (std::getline(in, line)) {
        if (line.size() < 3 || line[1] != ' ' || !stays_inside(line.substr(2))) continue;
        auto& list = line[0] == 'D' ? journal.folders : line[0] == 'F' ? journal.files : journal.removed;
        list.push_back(line.substr(2));
    }
    return journal;
}

// Puts back what a commit moved: its new files out, the old ones in, its new folders away.
// Each file went from staging/new into place after the old one went to staging/old,
// so where each one lies now says how far the commit got.
void roll_back(const fs::path& root, const fs::path& staging, const Journal& journal) {
    std::error_code ec;
    auto restore = [&](const std::string& relative) {
        const fs::path old = staging / "old" / relative;
        if (!exists_here(old)) return;
        fs::create_directories((root / relative).parent_path(), ec);
        fs::rename(old, root / relative, ec);
    };
    for (auto it = journal.files.rbegin(); it != journal.files.rend(); ++it) {
        if (!exists_here(staging / "new" / *it)) fs::remove(root / *it, ec); // moved in: ours
        restore(*it);
    }
    for (const auto& relative : journal.removed) restore(relative);
    for (auto it = journal.folders.rbegin(); it != journal.folders.rend(); ++it) fs::remove(root / *it, ec);
}

// After a commit: the folders that held only files of the old set go too.
void remove_emptied_folders(const fs::path& root, const Journal& journal) {
    std::error_code ec;
    for (const auto& relative : journal.removed) {
        for (fs::path folder = fs::path(relative).parent_path(); !folder.empty(); folder = folder.parent_path()) {
            if (!fs::remove(root / folder, ec)) break; // not empty, or gone
        }
    }
}

// The files of the set a sheet committed to the folder before, if it did.
std::vector<std::string> read_manifest(const fs::path& root) {
    std::vector<std::string> files;
    std::error_code ec;
    if (!fs::is_regular_file(fs::symlink_status(root / manifest_name, ec))) return files;
    std::ifstream in(root / manifest_name, std::ios::binary);
    std::string line;
    if (!std::getline(in, line) || line != manifest_header) return files;
    while (std::getline(in, line)) {
        if (stays_inside(line)) files.push_back(line);
    }
    return files;
}

// What a killed run left: rolled back (or, once committed, finished) and removed.
void tidy_interrupted_runs(const fs::path& root) {
    std::error_code ec;
    std::vector<fs::path> left;
    for (fs::directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.starts_with(staging_prefix) && it->symlink_status(ec).type() == fs::file_type::directory) {
            left.push_back(it->path());
        }
    }
    for (const fs::path& staging : left) {
        std::string what = "its staged files removed";
        if (const auto journal = read_journal(staging / "committing")) {
            roll_back(root, staging, *journal);
            what = "its half-done commit rolled back";
        } else if (const auto done = read_journal(staging / "committed")) {
            remove_emptied_folders(root, *done);
            what = "its finished commit tidied";
        }
        fs::remove_all(staging, ec);
        std::cerr << fmt::format("qtutor: note: {} held what an interrupted run left ({}): {}\n", root.string(),
                                 staging.filename().string(), what);
    }
}

fs::path make_staging(const fs::path& root) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
        fs::path candidate = root / fmt::format("{}{}-{}", staging_prefix, static_cast<long>(::getpid()), attempt);
        std::error_code ec;
        if (fs::create_directory(candidate, ec)) return candidate;
    }
    throw Error(fmt::format("cannot create a staging folder in {}", root.string()));
}

} // namespace

OutputFiles::OutputFiles(fs::path root, bool force, Kind kind) : m_root(std::move(root)), m_force(force), m_kind(kind) {
    std::error_code ec;
    m_made_root = !exists_here(m_root);
    fs::create_directories(m_root, ec);
    if (ec || !fs::is_directory(m_root)) {
        throw Error(fmt::format("cannot create the output folder {}: {}", m_root.string(), ec ? ec.message() : "not a folder"));
    }
    m_lock = ::open(m_root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (m_lock >= 0 && ::flock(m_lock, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
        ::close(m_lock);
        throw Error(fmt::format("another qtutor run is writing to {}; try again when it has finished", m_root.string()));
    }
    tidy_interrupted_runs(m_root); // the lock is ours: whatever staging there is, its run is gone
}

OutputFiles::~OutputFiles() {
    std::error_code ec;
    if (!m_staging.empty()) {
        fs::remove_all(m_staging, ec); // nothing half-written stays behind
        restore_stop_handlers();
    }
    if (m_made_root && !m_committed) fs::remove(m_root, ec); // only when still empty
    if (m_lock >= 0) ::close(m_lock);
}

void OutputFiles::protect_input(const fs::path& input) {
    struct stat info {};
    if (::stat(input.c_str(), &info) == 0) m_inputs.emplace_back(info.st_dev, info.st_ino);
}

void OutputFiles::check_target(const fs::path& relative, bool replaceable) const {
    if (!stays_inside(relative)) throw std::logic_error("output path leaves its folder: " + relative.string());
    const fs::path target = m_root / relative;
    fs::path at = m_root;
    std::error_code ec;
    for (auto part = relative.begin(); part != relative.end(); ++part) {
        at /= *part;
        const fs::file_type type = fs::symlink_status(at, ec).type();
        if (type == fs::file_type::not_found) return;
        if (std::next(part) != relative.end()) {
            if (type != fs::file_type::directory) {
                throw Error(fmt::format("{} is {} where the folder of {} must go", at.string(), kind_of(type),
                                        target.string()));
            }
            continue;
        }
        if (type != fs::file_type::regular) {
            throw Error(fmt::format("{} is {}; qtutor replaces regular files only", target.string(), kind_of(type)));
        }
        if (!replaceable) throw Error(fmt::format("{} exists already (use --force to overwrite)", target.string()));
        struct stat info {};
        if (::stat(target.c_str(), &info) == 0 &&
            std::find(m_inputs.begin(), m_inputs.end(), std::pair<std::uintmax_t, std::uintmax_t>(info.st_dev, info.st_ino)) !=
                m_inputs.end()) {
            throw Error(fmt::format("{} is an input of this run; write the output elsewhere", target.string()));
        }
    }
}

void OutputFiles::refuse_existing(const std::vector<fs::path>& relative_paths) const {
    for (const auto& relative : relative_paths) check_target(relative, m_force);
}

const fs::path& OutputFiles::staging() {
    if (m_staging.empty()) {
        m_staging = make_staging(m_root);
        install_stop_handlers();
    }
    return m_staging;
}

fs::path OutputFiles::staged_path(const fs::path& relative_path) {
    stop_if_asked(m_root);
    const fs::path staged = staging() / "new" / relative_path;
    std::error_code ec;
    fs::create_directories(staged.parent_path(), ec);
    if (ec) throw Error(fmt::format("cannot stage {} in {}: {}", relative_path.generic_string(), m_root.string(), ec.message()));
    return staged;
}

void OutputFiles::adopt(const fs::path& relative_path) {
    stop_if_asked(m_root);
    if (!exists_here(staging() / "new" / relative_path)) {
        throw Error(fmt::format("{} was not written", relative_path.string()));
    }
    m_files.push_back(relative_path.generic_string());
}

fs::path OutputFiles::write(const fs::path& relative_path, std::string_view text) {
    const fs::path staged = staged_path(relative_path);
    std::ofstream out(staged, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
        std::error_code ec;
        const auto space = fs::space(m_root, ec);
        throw Error(fmt::format("cannot write {} in {}{}", relative_path.generic_string(), m_root.string(),
                                !ec && space.available < text.size() ? ": no space left on the device" : ""));
    }
    m_files.push_back(relative_path.generic_string());
    return staged;
}

void OutputFiles::commit() {
    if (m_files.empty() && m_kind == Kind::files) {
        m_committed = true;
        return;
    }
    const fs::path& staging = this->staging();
    Journal journal;
    journal.files = m_files;
    if (m_kind == Kind::set) {
        // The manifest: this run's files, and the earlier set's unless this run replaces it.
        const std::vector<std::string> old_set = read_manifest(m_root);
        std::set<std::string> listed(m_files.begin(), m_files.end());
        for (const auto& file : old_set) {
            if (listed.contains(file)) continue;
            const fs::path target = m_root / file;
            if (!m_force) {
                if (exists_here(target)) listed.insert(file);
                continue;
            }
            try { // an old file that is no longer a plain file inside the folder is left alone
                check_target(file, true);
                if (fs::is_regular_file(fs::symlink_status(target))) journal.removed.push_back(file);
            } catch (const Error&) {
            }
        }
        std::string text(manifest_header);
        text += '\n';
        for (const auto& file : listed) text += file + '\n';
        write(fs::path(manifest_name), text);
        m_files.pop_back();
        journal.files.emplace_back(manifest_name);
    }
    std::set<std::string> folders;
    for (const auto& file : journal.files) {
        check_target(file, m_force || file == manifest_name);
        std::vector<std::string> chain;
        for (fs::path folder = fs::path(file).parent_path(); !folder.empty(); folder = folder.parent_path()) {
            if (exists_here(m_root / folder)) break;
            chain.push_back(folder.generic_string());
        }
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            if (folders.insert(*it).second) journal.folders.push_back(*it);
        }
    }

    const fs::path committing = staging / "committing";
    {
        std::ofstream out(staging / "journal", std::ios::binary);
        out << journal_text(journal);
        out.close();
        if (!out) throw Error(fmt::format("cannot write to {}: the files were not moved into place", m_root.string()));
    }
    fault("journal", committing);
    rename_or_throw(staging / "journal", committing, m_root);
    try {
        std::error_code ec;
        for (const auto& folder : journal.folders) {
            stop_if_asked(m_root);
            fault("folder", folder);
            if (!fs::create_directory(m_root / folder, ec) || ec) {
                throw Error(fmt::format("cannot create the folder {}: {}", (m_root / folder).string(),
                                        ec ? ec.message() : "it exists already"));
            }
        }
        for (const auto& file : journal.files) {
            stop_if_asked(m_root);
            const fs::path target = m_root / file;
            if (exists_here(target)) {
                fault("backup", file);
                fs::create_directories((staging / "old" / file).parent_path(), ec);
                rename_or_throw(target, staging / "old" / file, target);
            }
            fault("move", file);
            rename_or_throw(staging / "new" / file, target, target);
        }
        for (const auto& file : journal.removed) {
            stop_if_asked(m_root);
            fault("remove", file);
            fs::create_directories((staging / "old" / file).parent_path(), ec);
            rename_or_throw(m_root / file, staging / "old" / file, m_root / file);
        }
        fault("done", committing);
        rename_or_throw(committing, staging / "committed", m_root); // the commit point
    } catch (const Interrupted&) {
        roll_back(m_root, staging, journal);
        throw;
    } catch (const Error& e) {
        roll_back(m_root, staging, journal);
        throw Error(fmt::format("{}; {} is as it was", e.what(), m_root.string()));
    } catch (...) { // the backups are in the staging folder, which goes with this object
        roll_back(m_root, staging, journal);
        throw;
    }
    remove_emptied_folders(m_root, journal);
    m_committed = true;
}

void OutputFiles::undo() noexcept {
    if (!m_committed || m_staging.empty()) return;
    if (const auto journal = read_journal(m_staging / "committed")) roll_back(m_root, m_staging, *journal);
    m_committed = false;
}

int pending_interrupt() { return g_interrupt; }

void refuse_same_files(const std::vector<std::pair<std::string, fs::path>>& paths) {
    auto same = [](const fs::path& a, const fs::path& b) {
        std::error_code ec;
        if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec) && !ec;
        std::error_code ea;
        std::error_code eb;
        const fs::path ca = fs::weakly_canonical(fs::absolute(a), ea);
        const fs::path cb = fs::weakly_canonical(fs::absolute(b), eb);
        return !ea && !eb && ca == cb;
    };
    for (std::size_t i = 0; i < paths.size(); ++i) {
        for (std::size_t j = i + 1; j < paths.size(); ++j) {
            const auto& [what_a, a] = paths[i];
            const auto& [what_b, b] = paths[j];
            if (a.empty() || b.empty()) continue;
            if (same(a, b)) {
                throw Error(fmt::format("{} and {} name the same file ({}); nothing was written", what_a, what_b,
                                        b.string()));
            }
        }
    }
}

} // namespace qtutor::cli
