#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "support/scratch_folder.hpp"

namespace qtutor::testing {

// The program `name` found on PATH, or nothing.
std::optional<std::filesystem::path> find_on_path(const std::string& name);

// What a pdflatex run left: its exit status, its log and the PDF it wrote.
struct LatexRun {
    int status = -1;
    std::string log;
    std::filesystem::path pdf;
};

// Compiles `source` with pdflatex (nonstopmode, halting on the first error) in
// scratch_folder(stem). Throws std::runtime_error when the source cannot be written.
LatexRun compile_latex(const std::filesystem::path& pdflatex, const std::string& source, const std::string& stem);

// How far each "Overfull \hbox (12.3pt too wide)" of the log sticks out, in points.
std::vector<double> overfull_hbox_widths(const std::string& log);

// The lines of the log from each "Overfull \hbox" on, for a failure message.
std::string overfull_report(const std::string& log, double above_points);

// The text of the PDF by pdftotext (UTF-8, layout kept), or nothing when pdftotext is missing.
std::optional<std::string> pdf_text(const std::filesystem::path& pdf);

} // namespace qtutor::testing
