#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace qtutor::cli {

// pdflatex on the PATH, or nothing.
std::optional<std::filesystem::path> find_pdflatex();

struct PdfLimits {
    // pdflatex and all it starts are killed after this long (a template can loop for ever).
    std::chrono::milliseconds timeout{std::chrono::seconds(60)};
    // Where a failed run's LaTeX log is kept (its folders made); empty: nowhere.
    std::filesystem::path kept_log;
};

// Compiles the LaTeX text with pdflatex in a private temporary folder (shell
// escape off, no interaction, in a process group of its own) and returns the
// PDF's bytes. Throws qtutor::Error naming the PDF by `file`, with pdflatex's
// first error line (its first line starting with '!') or the time limit, and the
// kept log, when it fails.
std::string compile_pdf(const std::filesystem::path& pdflatex, std::string_view latex, std::string_view file,
                        const PdfLimits& limits = {});

// Removes the private folders (qtutor-pdf-PID-*) that runs killed while pdflatex
// worked (SIGKILL, a power cut) left in the temporary folder: those whose process is
// gone and that belong to this user. Returns their paths, for one line each.
std::vector<std::filesystem::path> remove_stale_pdf_folders();

// The PDFs in order as one PDF, each padded with a blank page to an even page
// count (duplex printing), by pdflatex with LaTeX's pdfpages: the pages are
// copied, not typeset again. Throws like compile_pdf.
std::string join_pdfs(const std::filesystem::path& pdflatex, const std::vector<std::string>& pdfs, std::string_view file,
                      const PdfLimits& limits = {});

} // namespace qtutor::cli
