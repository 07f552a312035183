#include "qtutor/cli/pdf_compiler.hpp"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <algorithm>
#include <chrono>
#include <csignal>

#include <fcntl.h>
#include <sys/stat.h>
#include <poll.h>
#include <sys/syscall.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "qtutor/core/base/errors.hpp"

extern char** environ;

namespace qtutor::cli {

namespace fs = std::filesystem;

namespace {

// "! Undefined control sequence." as "Undefined control sequence.".
std::string_view trimmed_error(std::string_view line) {
    line.remove_prefix(1);
    while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
    return line;
}

// The folders are named after the process, so that a later run can tell the folders
// of a killed run (whose process is gone) from those of a run still at work.
constexpr std::string_view folder_prefix = "qtutor-pdf-";

// A folder of our own under the system's temporary folder, removed on scope exit.
class TemporaryFolder {
public:
    TemporaryFolder() {
        std::error_code ec;
        const fs::path temp = fs::temp_directory_path(ec);
        if (ec) throw Error(fmt::format("no temporary folder for pdflatex (TMPDIR): {}", ec.message()));
        std::string pattern = (temp / fmt::format("{}{}-XXXXXX", folder_prefix, static_cast<long>(::getpid()))).string();
        if (::mkdtemp(pattern.data()) == nullptr) throw Error("cannot create a temporary folder for pdflatex");
        m_path = pattern;
    }
    ~TemporaryFolder() {
        std::error_code ec;
        fs::remove_all(m_path, ec);
    }
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    const fs::path& path() const { return m_path; }

private:
    fs::path m_path;
};

// The first "! ..." line of a TeX log, which says what went wrong, or nothing.
std::string first_error(const std::string& log) {
    std::istringstream in(log);
    std::string line;
    while (std::getline(in, line)) {
        if (line.starts_with("!")) return std::string(trimmed_error(line));
    }
    return "";
}

// lualatex's "Missing character: There is no 𓀀 (U+13000) in font …" (the
// preamble's \tracinglostchars=3 makes it an error) as "𓀀 (U+13000)", or nothing.
std::string missing_character(const std::string& log) {
    constexpr std::string_view marker = "Missing character: There is no ";
    const std::size_t at = log.find(marker);
    if (at == std::string::npos) return "";
    const std::size_t start = at + marker.size();
    const std::size_t end = log.find(" in font", start);
    return end == std::string::npos ? "" : log.substr(start, end - start);
}

// pdflatex stopped, by its first error line, where lualatex would go on: a
// character its fonts lack (the preamble's error for a character inputenc does
// not know, a glyph missing from the font, or a text command the encoding has not).
bool needs_unicode_engine(const std::string& error) {
    return error.find("needs LuaLaTeX") != std::string::npos || error.starts_with("Missing character:") ||
           error.find("unavailable in encoding") != std::string::npos;
}

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return std::move(bytes).str();
}

// Waits for the child until the deadline; false when it is still running then.
// A pidfd wakes us when it ends; without one (old kernels), short polls.
bool wait_until(pid_t pid, std::chrono::steady_clock::time_point deadline, int& status) {
    const int pidfd = static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
    for (;;) {
        const pid_t done = ::waitpid(pid, &status, WNOHANG);
        if (done == pid || (done < 0 && errno != EINTR)) break;
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            if (pidfd >= 0) ::close(pidfd);
            return false;
        }
        if (pidfd >= 0) {
            pollfd p{pidfd, POLLIN, 0};
            ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
        } else {
            ::usleep(20'000);
        }
    }
    if (pidfd >= 0) ::close(pidfd);
    return true;
}

} // namespace

std::vector<fs::path> remove_stale_pdf_folders() {
    std::vector<fs::path> removed;
    std::error_code ec;
    const fs::path temp = fs::temp_directory_path(ec);
    if (ec) return removed;
    for (fs::directory_iterator it(temp, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (!name.starts_with(folder_prefix)) continue;
        // qtutor-pdf-PID-XXXXXX: a folder of ours, of a process that no longer exists.
        const std::string rest = name.substr(folder_prefix.size());
        const std::size_t dash = rest.find('-');
        if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789") != dash) continue;
        const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
        struct stat st {};
        if (::lstat(it->path().c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::getuid()) continue;
        if (pid <= 0 || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
        std::error_code remove_error;
        fs::remove_all(it->path(), remove_error);
        if (!remove_error) removed.push_back(it->path());
    }
    return removed;
}

namespace {

// The program on the PATH, or nothing.
std::optional<fs::path> find_program(std::string_view name) {
    const char* path = std::getenv("PATH");
    if (path == nullptr) return std::nullopt;
    std::stringstream folders(path);
    std::string folder;
    while (std::getline(folders, folder, ':')) {
        const fs::path candidate = fs::path(folder.empty() ? "." : folder) / name;
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return std::nullopt;
}

} // namespace

std::optional<TexEngines> find_tex_engines() {
    std::optional<fs::path> pdflatex = find_program("pdflatex");
    if (!pdflatex) return std::nullopt;
    return TexEngines{std::move(*pdflatex), find_program("lualatex")};
}

namespace {

void write_bytes(const fs::path& path, std::string_view bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw Error("cannot write the input files for pdflatex");
}

// What one run of a TeX program gave: the PDF, or why not and its log.
struct TexRun {
    std::optional<std::string> pdf;
    std::string cause;
    std::optional<std::string> log; // nothing when the program wrote none
    bool keep_log = true;            // false when the cause says all there is
};

// One run of pdflatex or lualatex on the document, with `inputs` (file names and
// bytes) beside it for it to read.
TexRun run_tex(const fs::path& engine, std::string_view latex,
               const std::vector<std::pair<std::string, std::string_view>>& inputs, const PdfLimits& limits) {
    const TemporaryFolder work;
    const fs::path source = work.path() / "document.tex";
    write_bytes(source, latex);
    for (const auto& [name, bytes] : inputs) write_bytes(work.path() / name, bytes);

    const std::string output_dir = "-output-directory=" + work.path().string();
    const fs::path program = fs::absolute(engine); // found from the work folder too
    std::vector<std::string> args = {program.string(), "-interaction=nonstopmode", "-halt-on-error",
                                     "-no-shell-escape", output_dir, source.string()};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    // pdflatex talks a lot: its output goes to a file, never to our terminal.
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string console = (work.path() / "console.txt").string();
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, console.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    // Inputs are found by name from the work folder (TeX reads no absolute path we would have to escape).
    if (!inputs.empty()) posix_spawn_file_actions_addchdir_np(&actions, work.path().c_str());
    // A process group of its own, so that a timeout stops whatever pdflatex started too.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, program.c_str(), &actions, &attributes, argv.data(), environ);
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) throw Error(fmt::format("cannot run {}", engine.string()));

    int status = 0;
    const bool finished = wait_until(pid, std::chrono::steady_clock::now() + limits.timeout, status);
    if (!finished) {
        ::kill(-pid, SIGKILL);
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
    }
    const fs::path produced = work.path() / "document.pdf";
    if (!finished || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(produced)) {
        TexRun failed;
        const fs::path log = work.path() / "document.log";
        if (fs::exists(log)) failed.log = read_file(log);
        if (!finished) {
            failed.cause = fmt::format("stopped after {} s (a template that loops?)",
                                       std::chrono::duration_cast<std::chrono::seconds>(limits.timeout).count());
        } else {
            failed.cause = first_error(failed.log.value_or(""));
            if (failed.cause.empty()) failed.cause = "no error line in its log";
        }
        return failed;
    }
    std::ifstream in(produced, std::ios::binary);
    if (!in) throw Error(fmt::format("cannot read the PDF {} wrote", engine.filename().string()));
    return TexRun{read_file(produced), "", std::nullopt};
}

// The PDF of a run, or an Error naming the file, the program and the cause, with
// the log kept where `limits` says.
std::string pdf_or_error(TexRun run, const fs::path& engine, std::string_view file, const PdfLimits& limits) {
    if (run.pdf) return std::move(*run.pdf);
    std::string kept;
    if (!limits.kept_log.empty() && run.log && run.keep_log) {
        std::error_code ec;
        fs::create_directories(limits.kept_log.parent_path(), ec);
        std::ofstream out(limits.kept_log, std::ios::binary | std::ios::trunc);
        out << *run.log;
        kept = out ? fmt::format(" (log kept in {})", limits.kept_log.string()) : "";
    }
    throw Error(fmt::format("{} failed on {}: {}{}", engine.filename().string(), file, run.cause, kept));
}

} // namespace

std::string compile_pdf(const TexEngines& engines, std::string_view latex, std::string_view file,
                        const PdfLimits& limits) {
    TexRun run = run_tex(engines.pdflatex, latex, {}, limits);
    if (run.pdf || !needs_unicode_engine(run.cause)) return pdf_or_error(std::move(run), engines.pdflatex, file, limits);
    if (!engines.lualatex) {
        run.cause += "; lualatex prints it, and is not installed (scripts/install-deps --pdf installs it)";
        return pdf_or_error(std::move(run), engines.pdflatex, file, limits);
    }
    run = run_tex(*engines.lualatex, latex, {}, limits);
    if (const std::string character = missing_character(run.log.value_or("")); !run.pdf && !character.empty()) {
        run.cause = fmt::format("no font of qtutor's PDFs has the character {}", character);
        run.keep_log = false;
    }
    return pdf_or_error(std::move(run), *engines.lualatex, file, limits);
}

std::string join_pdfs(const fs::path& pdflatex, const std::vector<std::string>& pdfs, std::string_view file,
                      const PdfLimits& limits) {
    // \pdfximage counts a part's pages; an odd count gets pdfpages' empty page ({}).
    // fitpaper keeps each page's own size, the blank one that of the page before it.
    std::string latex = "\\documentclass{article}\n\\usepackage{pdfpages}\n"
                        "\\newcommand\\padded[1]{\\pdfximage{#1}\\ifodd\\pdflastximagepages\\relax"
                        "\\includepdf[pages={-,{}},fitpaper]{#1}\\else\\includepdf[pages=-,fitpaper]{#1}\\fi}\n"
                        "\\begin{document}\n";
    std::vector<std::pair<std::string, std::string_view>> inputs;
    for (std::size_t i = 0; i < pdfs.size(); ++i) {
        inputs.emplace_back(fmt::format("part-{}.pdf", i + 1), pdfs[i]);
        latex += fmt::format("\\padded{{{}}}\n", inputs.back().first);
    }
    latex += "\\end{document}\n";
    return pdf_or_error(run_tex(pdflatex, latex, inputs, limits), pdflatex, file, limits);
}

} // namespace qtutor::cli
