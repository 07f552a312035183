#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace qtutor::cli {

// pdflatex on the PATH, or nothing.
std::optional<std::filesystem::path> find_pdflatex();

// Compiles the LaTeX text with pdflatex in a private temporary folder (shell
// escape off, no interaction) and writes the PDF to `pdf`. Throws
// qtutor::Error with pdflatex's first error line when it fails.
void compile_pdf(const std::filesystem::path& pdflatex, std::string_view latex, const std::filesystem::path& pdf);

} // namespace qtutor::cli
