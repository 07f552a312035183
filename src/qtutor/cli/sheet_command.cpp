#include "qtutor/cli/sheet_command.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "qtutor/cli/output_files.hpp"
#include "qtutor/cli/pdf_compiler.hpp"
#include "qtutor/cli/progress.hpp"
#include "qtutor/cli/roster.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/base/random.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/render/text/file_name.hpp"
#include "qtutor/render/sheet/moodle_xml.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"
#include "qtutor/render/picture/sheet_pictures.hpp"
#include "qtutor/render/sheet/template_set.hpp"

namespace qtutor::cli {

namespace fs = std::filesystem;

namespace {

struct Formats {
    bool markdown = false;
    bool latex = false;
    bool pdf = false;
    bool json = false;
    bool html = false;
    bool moodle = false;
};

Formats parse_formats(const std::vector<std::string>& names) {
    Formats f;
    for (const auto& name : names) {
        if (name == "md") f.markdown = true;
        else if (name == "tex") f.latex = true;
        else if (name == "pdf") f.pdf = true;
        else if (name == "json") f.json = true;
        else if (name == "html") f.html = true;
        else if (name == "moodle") f.moodle = true;
        else throw Error(fmt::format("unknown format '{}' (use md, tex, pdf, json, html, moodle)", name));
    }
    return f;
}

// The variants to make: one per roster entry, or one anonymous sheet.
struct VariantPlan {
    std::optional<Student> student;
    fs::path folder; // relative to the output folder; empty for the anonymous sheet
    std::uint64_t seed;
};

// A variant's worksheet and answer key in one format.
struct Documents {
    std::string worksheet;
    std::string answer_key;
};

std::vector<VariantPlan> plan_variants(const SheetOptions& options) {
    if (options.students.empty()) return {VariantPlan{std::nullopt, {}, options.seed}};
    std::vector<VariantPlan> plans;
    std::map<std::string, std::string> id_of_folder;
    for (auto& entry : read_roster(options.students)) {
        const std::string folder = safe_file_name(entry.id);
        const auto [it, inserted] = id_of_folder.emplace(folder, entry.id);
        if (!inserted) {
            throw Error(fmt::format("{}: student ids '{}' and '{}' would share the folder '{}'", options.students,
                                    it->second, entry.id, folder));
        }
        const std::uint64_t seed = derive_seed(options.seed, entry.id);
        plans.push_back({Student{std::move(entry.id), std::move(entry.name)}, folder, seed});
    }
    return plans;
}

// The files one variant gets, relative to the output folder.
std::vector<fs::path> variant_files(const VariantPlan& plan, const Formats& formats) {
    std::vector<fs::path> files;
    if (formats.markdown) files.insert(files.end(), {plan.folder / "worksheet.md", plan.folder / "answer-key.md"});
    if (formats.latex) files.insert(files.end(), {plan.folder / "worksheet.tex", plan.folder / "answer-key.tex"});
    if (formats.pdf) files.insert(files.end(), {plan.folder / "worksheet.pdf", plan.folder / "answer-key.pdf"});
    if (formats.html) files.insert(files.end(), {plan.folder / "worksheet.html", plan.folder / "answer-key.html"});
    return files;
}

} // namespace

void setup_sheet(CLI::App& app, int* status) {
    auto options = std::make_shared<SheetOptions>();
    CLI::App* sheet = app.add_subcommand("sheet", "Make a homework sheet with its worked answer key, one variant per student");
    sheet->add_option("--sections", options->sections,
                      "Sections, chapter numbers or kinds, comma-separated (all, norm, 5.c, product, ...)")
        ->delimiter(',')
        ->capture_default_str();
    sheet->add_option("--count", options->count, "Exercises per section")->check(CLI::Range(1, 50))->capture_default_str();
    sheet->add_option("--seed", options->seed, "Seed: the same seed gives the same sheet")->capture_default_str();
    sheet->add_option("--difficulty", options->difficulty, "easy, medium or hard")
        ->check(CLI::IsMember({"easy", "medium", "hard"}))
        ->capture_default_str();
    sheet->add_option("--title", options->title, "Title of the sheet")->capture_default_str();
    sheet->add_option("--school", options->school, "School, printed in the header");
    sheet->add_option("--course", options->course, "Course, printed in the header");
    sheet->add_option("--date", options->date, "Date, printed in the header");
    sheet->add_option("--points", options->points, "Points per exercise")->check(CLI::Range(1, 100))->capture_default_str();
    sheet->add_option("--students", options->students, "Roster CSV with columns id,name: one variant per student");
    sheet->add_option("--formats", options->formats, "Output formats: md, tex, pdf, json, html, moodle")
        ->delimiter(',')
        ->capture_default_str();
    sheet->add_option("--out", options->out, "Output folder")->capture_default_str();
    sheet->add_option("--templates", options->templates, "Folder with templates overriding the built-in ones");
    sheet->add_flag("--force", options->force, "Overwrite files that exist already");
    sheet->add_flag("--rationalize", options->rationalize, "Write 1/√7 as √7/7 in the answer keys");
    sheet->add_flag("--no-pictures", options->no_pictures,
                    "Leave the pictures of the rotations out of the answer keys");
    sheet->add_flag("-q,--quiet", options->quiet, "No progress line");
    sheet->callback([options, status] { *status = run_sheet(*options); });
}

int run_sheet(const SheetOptions& options) {
    const Formats formats = parse_formats(options.formats);
    const GeneratorSpec& spec = generator_spec();
    const std::vector<std::string> sections = resolve_sections(options.sections, spec);
    const Difficulty difficulty = *difficulty_from_name(options.difficulty);
    const TemplateSet templates =
        options.templates.empty() ? TemplateSet::built_in() : TemplateSet::from_directory(options.templates);
    std::optional<fs::path> pdflatex;
    if (formats.pdf) {
        pdflatex = find_pdflatex();
        if (!pdflatex) {
            throw Error("pdf needs pdflatex, which is not installed (scripts/install-deps --pdf installs TeX Live), "
                        "or leave pdf out of --formats");
        }
    }
    const std::vector<VariantPlan> plans = plan_variants(options);
    const bool with_roster = !options.students.empty();

    OutputFiles out(options.out, options.force);
    // Before any work, so that nothing is lost: every file of the run is checked,
    // a variant at a time (a roster's list of files is not kept). The SVG files a
    // Markdown answer key links to have the same names for every variant.
    const std::vector<std::string> pictures = formats.markdown && !options.no_pictures
                                                  ? planned_picture_files(sections, options.count, spec)
                                                  : std::vector<std::string>{};
    std::size_t file_count = 0;
    for (const auto& plan : plans) {
        std::vector<fs::path> files = variant_files(plan, formats);
        for (const auto& picture : pictures) files.push_back(plan.folder / picture);
        out.refuse_existing(files);
        file_count += files.size();
    }
    std::vector<fs::path> shared_files;
    if (formats.json) shared_files.push_back("answer-key.json");
    if (formats.moodle) shared_files.push_back("moodle.xml");
    if (formats.pdf && with_roster) shared_files.push_back("worksheets.pdf");
    out.refuse_existing(shared_files);
    file_count += shared_files.size();

    SheetHeader header{options.title, options.school, options.course, options.date, options.points};
    header.pictures = !options.no_pictures;
    PrintOptions print_options;
    print_options.rationalize = options.rationalize;

    std::optional<std::ofstream> json_file;
    std::optional<AnswerKeyWriter> key;
    if (formats.json) {
        json_file.emplace(out.staged_path("answer-key.json"), std::ios::binary);
        key.emplace(*json_file,
                    SheetInfo{header, options.seed, options.difficulty, sections, options.count}, print_options);
    }
    std::optional<std::ofstream> moodle_file;
    std::optional<MoodleXmlWriter> moodle;
    if (formats.moodle) {
        moodle_file.emplace(out.staged_path("moodle.xml"), std::ios::binary);
        moodle.emplace(*moodle_file, header, print_options);
    }

    Progress progress(plans.size(), options.quiet);
    std::vector<SheetVariant> for_combined_pdf;
    for (const auto& plan : plans) {
        SheetVariant variant{plan.student, plan.seed, {}};
        for (auto& exercise : generate_exercises(sections, options.count, difficulty, spec, plan.seed)) {
            Solution solution = solve(exercise.problem);
            variant.items.push_back({std::move(exercise), std::move(solution)});
        }
        // Three pieces of work that only read the variant, run side by side (two
        // cores): the streamed JSON key and Moodle bank (each writer owns its file),
        // the LaTeX documents, and here the Markdown ones. Only this thread writes
        // through `out`. The futures are declared after the variant, so that leaving
        // the loop early (an error) waits for them before the variant goes.
        std::future<void> streamed;
        if (key || moodle) {
            streamed = std::async(std::launch::async, [&] {
                if (key) key->add(variant);
                if (moodle) moodle->add(variant);
            });
        }
        std::future<Documents> latex;
        if (formats.latex || formats.pdf) {
            latex = std::async(std::launch::async, [&] {
                return Documents{render_worksheet(header, variant, DocumentFormat::Latex, templates, print_options),
                                 render_answer_key(header, variant, DocumentFormat::Latex, templates, print_options)};
            });
        }
        if (formats.markdown) {
            out.write(plan.folder / "worksheet.md",
                      render_worksheet(header, variant, DocumentFormat::Markdown, templates, print_options));
            out.write(plan.folder / "answer-key.md",
                      render_answer_key(header, variant, DocumentFormat::Markdown, templates, print_options));
            if (header.pictures) {
                for (const auto& [file, svg] : picture_files(variant)) {
                    if (std::find(pictures.begin(), pictures.end(), file) == pictures.end()) {
                        throw std::logic_error("picture " + file + " was not planned");
                    }
                    out.write(plan.folder / file, svg);
                }
            }
        }
        if (latex.valid()) {
            const Documents tex = latex.get(); // rethrows what rendering threw
            if (formats.latex) {
                out.write(plan.folder / "worksheet.tex", tex.worksheet);
                out.write(plan.folder / "answer-key.tex", tex.answer_key);
            }
            if (formats.pdf) {
                compile_pdf(*pdflatex, tex.worksheet, out.staged_path(plan.folder / "worksheet.pdf"));
                out.adopt(plan.folder / "worksheet.pdf");
                compile_pdf(*pdflatex, tex.answer_key, out.staged_path(plan.folder / "answer-key.pdf"));
                out.adopt(plan.folder / "answer-key.pdf");
            }
        }
        if (formats.html) {
            out.write(plan.folder / "worksheet.html",
                      render_worksheet(header, variant, DocumentFormat::Html, templates, print_options));
            out.write(plan.folder / "answer-key.html",
                      render_answer_key(header, variant, DocumentFormat::Html, templates, print_options));
        }
        if (streamed.valid()) streamed.get(); // rethrows what the writers threw
        if (formats.pdf && with_roster) for_combined_pdf.push_back(std::move(variant));
        progress.advance(plan.student ? plan.student->id : "sheet");
    }
    if (formats.pdf && with_roster) {
        compile_pdf(*pdflatex, render_combined_worksheets(header, for_combined_pdf, templates, print_options),
                    out.staged_path("worksheets.pdf"));
        out.adopt("worksheets.pdf");
    }
    if (key) {
        key->finish();
        json_file->close();
        if (!*json_file) throw Error("cannot write answer-key.json");
        out.adopt("answer-key.json");
    }
    if (moodle) {
        moodle->finish();
        moodle_file->close();
        if (!*moodle_file) throw Error("cannot write moodle.xml");
        out.adopt("moodle.xml");
    }
    out.commit();
    progress.done(fmt::format("wrote {} file(s) to {}", file_count, options.out));
    return 0;
}

} // namespace qtutor::cli
