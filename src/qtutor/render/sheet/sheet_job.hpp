#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "qtutor/core/generate/exercise_points.hpp"
#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"
#include "qtutor/render/sheet/sheet_sink.hpp"
#include "qtutor/render/sheet/template_set.hpp"

// The sheet use case: a class list and the sheet's options in, every
// variant's and the class's files out, through a SheetSink. `qtutor sheet`,
// the tests and the benchmark call run_sheet_job; a build without threads or
// a disk (the browser) can too, with SheetThreads::sequential and a MemorySheetSink.
namespace qtutor {

// The formats a sheet is written in.
enum class SheetFormat { Markdown, Latex, Pdf, Json, Html, Moodle, Practice };

// The formats named md, tex, pdf, json, html, moodle and practice (repeats allowed).
// Throws qtutor::Error naming an unknown name and listing the known ones.
std::set<SheetFormat> parse_sheet_formats(const std::vector<std::string>& names);

// Whether a variant's formats are rendered side by side on worker threads
// (only the calling thread writes) or one after another on the calling thread,
// for builds without threads. Both give the same bytes.
enum class SheetThreads { parallel, sequential };

// The PDF of a LaTeX document, as bytes; `file` names the PDF in messages, by its path in
// the output folder (s01/worksheet.pdf).
// Throws qtutor::Error when compiling fails.
using PdfCompiler = std::function<std::string(std::string_view latex, std::string_view file)>;

// One PDF of the given PDFs in order, each padded with a blank page to an even
// page count, so that a duplex printer starts each on a sheet of its own; `file`
// names it in messages. Throws qtutor::Error when joining fails.
using PdfJoiner = std::function<std::string(const std::vector<std::string>& pdfs, std::string_view file)>;

// Called on the calling thread with done = 0 before the first variant, then
// after each with the variant's label: its student id, or "sheet".
using SheetProgress = std::function<void(std::size_t done, std::size_t total, std::string_view label)>;

// What a sheet is made from, its options already read.
struct SheetJobOptions {
    std::set<SheetFormat> formats{SheetFormat::Markdown, SheetFormat::Latex, SheetFormat::Json};
    std::vector<std::string> sections; // section selectors, as resolve_sections gives them
    int count_per_section = 2;
    std::uint64_t seed = 1;
    Difficulty difficulty = Difficulty::Medium;
    // A plan file's sections, each with its own count, level, angles and axes; when
    // not empty it is what the sheet draws, and the three fields above are its
    // defaults, which the key reports (planned_sections).
    std::vector<SectionPlan> plan;
    SheetHeader header; // header.pictures: the answer keys draw the rotations
    PointsRule points;  // over the kinds' defaults (content/sections.json)
    PrintOptions print;
    TemplateSet templates = TemplateSet::built_in();
    std::string roster_name; // names the roster in messages (its file)
    PdfCompiler compile_pdf; // required for SheetFormat::Pdf
    PdfJoiner join_pdfs;     // required for SheetFormat::Pdf with a roster: the class's PDFs to print
    SheetThreads threads = SheetThreads::parallel;
};

// What the sheet draws: options.plan, or else each of options.sections with
// count_per_section exercises at options.difficulty.
std::vector<SectionPlan> planned_sections(const SheetJobOptions& options);

// Makes the sheet and returns how many files it wrote: one variant per student
// of the roster, in a folder named by safe_file_name(id), with the exercises
// of derive_seed(seed, id) and their solutions (without a roster, one variant
// of `seed` in the sheet's folder), and each requested format's files of the
// variants and of the class. Before any work, the sink is told every file
// (SheetSink::reserve). Same inputs give the same bytes. Throws qtutor::Error
// when two ids would share a folder, and what generating, solving, rendering,
// compiling and the sink throw, leaving the sink with part of the files;
// std::invalid_argument for pdf without compile_pdf (or, with a roster, join_pdfs).
std::size_t run_sheet_job(const std::vector<Student>& roster, const SheetJobOptions& options, SheetSink& sink,
                          const SheetProgress& progress = {});

} // namespace qtutor
