#include "qtutor/cli/pdf_compiler.hpp"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "qtutor/core/base/errors.hpp"

extern char** environ;

namespace qtutor::cli {

namespace fs = std::filesystem;

namespace {

// A folder of our own under the system's temporary folder, removed on scope exit.
class TemporaryFolder {
public:
    TemporaryFolder() {
        std::string pattern = (fs::temp_directory_path() / "qtutor-pdf-XXXXXX").string();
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

// The first "! ..." line of a pdflatex log, which says what went wrong.
std::string first_error(const fs::path& log) {
    std::ifstream in(log);
    std::string line;
    while (std::getline(in, line)) {
        if (line.starts_with("! ")) return line.substr(2);
    }
    return "see the LaTeX log";
}

} // namespace

std::optional<fs::path> find_pdflatex() {
    const char* path = std::getenv("PATH");
    if (path == nullptr) return std::nullopt;
    std::stringstream folders(path);
    std::string folder;
    while (std::getline(folders, folder, ':')) {
        const fs::path candidate = fs::path(folder.empty() ? "." : folder) / "pdflatex";
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return std::nullopt;
}

std::string compile_pdf(const fs::path& pdflatex, std::string_view latex, std::string_view file) {
    const TemporaryFolder work;
    const fs::path source = work.path() / "document.tex";
    {
        std::ofstream out(source, std::ios::binary);
        out.write(latex.data(), static_cast<std::streamsize>(latex.size()));
        if (!out) throw Error("cannot write the LaTeX file for pdflatex");
    }

    const std::string output_dir = "-output-directory=" + work.path().string();
    std::vector<std::string> args = {pdflatex.string(), "-interaction=nonstopmode", "-halt-on-error",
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
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, pdflatex.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) throw Error(fmt::format("cannot run {}", pdflatex.string()));

    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    const fs::path produced = work.path() / "document.pdf";
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(produced)) {
        throw Error(fmt::format("pdflatex failed on {}: {}", file, first_error(work.path() / "document.log")));
    }
    std::ifstream in(produced, std::ios::binary);
    if (!in) throw Error(fmt::format("cannot read the PDF pdflatex wrote for {}", file));
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return std::move(bytes).str();
}

} // namespace qtutor::cli
