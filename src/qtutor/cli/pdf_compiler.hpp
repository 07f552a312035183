#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace qtutor::cli {

// The TeX programs PDFs are made with: pdflatex, and LuaLaTeX for documents
// with text pdflatex has no font for (a name in Chinese, Greek, Arabic, …),
// which are the few that need its slower start.
struct TexEngines {
    std::filesystem::path pdflatex;
    std::optional<std::filesystem::path> lualatex; // nothing when it is not installed
};

// pdflatex and lualatex on the PATH; nothing without pdflatex.
std::optional<TexEngines> find_tex_engines();

struct PdfLimits {
    // pdflatex and all it starts are killed after this long (a template can loop for ever).
    std::chrono::milliseconds timeout{std::chrono::seconds(60)};
    // Where a failed run's LaTeX log is kept (its folders made); empty: nowhere.
    std::filesystem::path kept_log;
};

// Compiles the LaTeX text in a private temporary folder (shell escape off, no
// interaction, in a process group of its own) and returns the PDF's bytes: with
// pdflatex, and again with lualatex when pdflatex stops on a character it has no
// font for (the preamble makes that an error, never a "?"). Throws qtutor::Error
// naming the PDF by `file` when it fails: with a character no font has, that
// character; otherwise the program's first error line (its first line starting
// with '!') or the time limit; and the kept log.
std::string compile_pdf(const TexEngines& engines, std::string_view latex, std::string_view file,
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
