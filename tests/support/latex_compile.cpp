#include "support/latex_compile.hpp"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "support/run_process.hpp"

namespace qtutor::testing {

namespace fs = std::filesystem;

namespace {

std::string read_all(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace

std::optional<fs::path> find_on_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    if (path == nullptr) return std::nullopt;
    std::stringstream folders(path);
    std::string folder;
    while (std::getline(folders, folder, ':')) {
        if (folder.empty()) continue;
        const fs::path candidate = fs::path(folder) / name;
        std::error_code error;
        if (fs::is_regular_file(candidate, error)) return candidate;
    }
    return std::nullopt;
}

LatexRun compile_latex(const fs::path& pdflatex, const std::string& source, const std::string& stem) {
    const fs::path folder = scratch_folder(stem);
    const fs::path tex = folder / (stem + ".tex");
    {
        std::ofstream out(tex, std::ios::binary);
        out << source;
        if (!out) throw std::runtime_error("cannot write " + tex.string());
    }
    const ProcessResult result = run_process(
        pdflatex.string(), {"-interaction=nonstopmode", "-halt-on-error", "-output-directory=" + folder.string(), tex.string()});
    LatexRun run;
    run.status = result.status;
    run.log = read_all(folder / (stem + ".log"));
    if (run.log.empty()) run.log = result.out + result.err;
    run.pdf = folder / (stem + ".pdf");
    return run;
}

std::vector<double> overfull_hbox_widths(const std::string& log) {
    static const std::regex overfull(R"(Overfull \\hbox \(([0-9.]+)pt too wide\))");
    std::vector<double> widths;
    for (auto it = std::sregex_iterator(log.begin(), log.end(), overfull); it != std::sregex_iterator(); ++it) {
        widths.push_back(std::stod((*it)[1].str()));
    }
    return widths;
}

std::string overfull_report(const std::string& log, double above_points) {
    static const std::regex overfull(R"(Overfull \\hbox \(([0-9.]+)pt too wide\))");
    std::string report;
    for (auto it = std::sregex_iterator(log.begin(), log.end(), overfull); it != std::sregex_iterator(); ++it) {
        if (std::stod((*it)[1].str()) <= above_points) continue;
        const auto start = static_cast<std::size_t>(it->position());
        report += log.substr(start, 600) + "\n----\n";
    }
    return report;
}

std::optional<std::string> pdf_text(const fs::path& pdf) {
    const auto pdftotext = find_on_path("pdftotext");
    if (!pdftotext) return std::nullopt;
    const ProcessResult result = run_process(pdftotext->string(), {"-enc", "UTF-8", pdf.string(), "-"});
    if (result.status != 0) return std::nullopt;
    return result.out;
}

} // namespace qtutor::testing
