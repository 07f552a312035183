#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace qtutor::cli {

// pdflatex on the PATH, or nothing.
std::optional<std::filesystem::path> find_pdflatex();

// Compiles the LaTeX text with pdflatex in a private temporary folder (shell
// escape off, no interaction) and returns the PDF's bytes. Throws
// qtutor::Error with pdflatex's first error line, naming the PDF by `file`, when it fails.
std::string compile_pdf(const std::filesystem::path& pdflatex, std::string_view latex, std::string_view file);

} // namespace qtutor::cli
