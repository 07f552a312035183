#include "qtutor/cli/sheet_command.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/cli/output_files.hpp"
#include "qtutor/cli/pdf_compiler.hpp"
#include "qtutor/cli/progress.hpp"
#include "qtutor/cli/roster.hpp"
#include "qtutor/cli/sheet_plan.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/generate/exercise_points.hpp"
#include "qtutor/render/key/field_limits.hpp"
#include "qtutor/render/sheet/sheet_job.hpp"

namespace qtutor::cli {

namespace fs = std::filesystem;

namespace {

// A file the job streams, written into the staging folder and adopted when closed.
class StagedStream final : public StreamedFile {
public:
    StagedStream(OutputFiles& files, fs::path file)
        : m_files(files), m_file(std::move(file)), m_stream(m_files.staged_path(m_file), std::ios::binary) {}
    std::ostream& stream() override { return m_stream; }
    void close() override {
        m_stream.close();
        if (!m_stream) throw Error(fmt::format("cannot write {} in {}", m_file.generic_string(), m_files.root().string()));
        m_files.adopt(m_file);
    }

private:
    OutputFiles& m_files;
    fs::path m_file;
    std::ofstream m_stream;
};

// The job's files, staged in the output folder until commit() moves them all
// into place as one set. The folder is made (and locked) when the job first
// names its files, after it has checked the roster, as before the job existed.
class StagedSink final : public SheetSink {
public:
    StagedSink(fs::path root, bool force, fs::path roster)
        : m_root(std::move(root)), m_force(force), m_roster(std::move(roster)) {}
    void reserve(const std::vector<fs::path>& files) override { output().refuse_existing(files); }
    void write(const fs::path& file, std::string_view bytes) override { output().write(file, bytes); }
    std::unique_ptr<StreamedFile> open(const fs::path& file) override {
        return std::make_unique<StagedStream>(output(), file);
    }
    void commit() { output().commit(); }

private:
    OutputFiles& output() {
        if (!m_output) {
            m_output.emplace(m_root, m_force, OutputFiles::Kind::set);
            if (!m_roster.empty()) m_output->protect_input(m_roster);
        }
        return *m_output;
    }

    fs::path m_root;
    bool m_force;
    fs::path m_roster;
    std::optional<OutputFiles> m_output;
};

} // namespace

void setup_sheet(CLI::App& app, int* status) {
    auto options = std::make_shared<SheetOptions>();
    CLI::App* sheet = app.add_subcommand("sheet", "Make a homework sheet with its worked answer key, one variant per student");
    CLI::Option* sections = sheet->add_option("--sections", options->sections,
                      "Sections, chapter numbers or kinds, comma-separated (all, norm, 5.c, product, ...)")
        ->delimiter(',')
        ->capture_default_str();
    CLI::Option* count = sheet->add_option("--count", options->count, "Exercises per section")->check(CLI::Range(1, max_count_per_section))->capture_default_str();
    add_seed_option(*sheet, options->seed, "Seed: the same seed gives the same sheet")->capture_default_str();
    CLI::Option* difficulty = sheet->add_option("--difficulty", options->difficulty, "easy, medium or hard")
        ->check(CLI::IsMember({"easy", "medium", "hard"}))
        ->capture_default_str();
    sheet->add_option("--title", options->title, "Title of the sheet")->capture_default_str();
    sheet->add_option("--school", options->school, "School, printed in the header");
    sheet->add_option("--course", options->course, "Course, printed in the header");
    sheet->add_option("--date", options->date, "Date, printed in the header");
    CLI::Option* points = sheet->add_option("--points", options->points,
                      "Points: N for every exercise, or KIND=N / SECTION=N, comma-separated "
                      "(default: each kind's own, from 2 for a norm to 9 for a rotated vector)")
        ->delimiter(',');
    sheet->add_option("--plan", options->plan,
                      "Plan file (JSON): per section its count, level, points, angles and axes, instead of "
                      "--sections, --count, --difficulty and --points (doc/SHEETS.md)")
        ->excludes(sections)
        ->excludes(count)
        ->excludes(difficulty)
        ->excludes(points);
    sheet->add_option("--students", options->students, "Roster CSV with columns id,name: one variant per student");
    add_encoding_option(*sheet, options->encoding, "the roster");
    sheet->add_option("--formats", options->formats, "Output formats: md, tex, pdf, json, html, moodle, practice (practice.html: answer boxes checked "
                      "in the browser, hints, offline)")
        ->delimiter(',')
        ->capture_default_str();
    sheet->add_option("--out", options->out, "Output folder")->capture_default_str();
    sheet->add_option("--templates", options->templates, "Folder with templates overriding the built-in ones");
    sheet->add_option("--pdf-timeout", options->pdf_timeout, "Seconds pdflatex may take for one PDF before it is stopped")
        ->check(CLI::Range(1, 3600))
        ->capture_default_str();
    sheet->add_option("--significant-figures", options->significant_figures,
                      "Decimal answers count when right to this many significant figures (the keys and worksheets say so)")
        ->check(CLI::Range(1, max_significant_figures))
        ->capture_default_str();
    sheet->add_option("--angle-tolerance", options->angle_tolerance, "Degrees an angle answer may be off by")
        ->check(CLI::Range(0.001, max_angle_tolerance_degrees))
        ->capture_default_str();
    sheet->add_flag("--force", options->force, "Replace the set an earlier run wrote to --out, and files in the way");
    sheet->add_flag("--rationalize", options->rationalize, "Write 1/√7 as √7/7 in the answer keys");
    sheet->add_flag("--no-pictures", options->no_pictures,
                    "Leave the pictures of the rotations out of the answer keys");
    sheet->add_flag("--exam", options->exam,
                    "An exam: worksheets without the sections' rules and formulas, with a line of instructions");
    sheet->add_flag("-q,--quiet", options->quiet, "No progress line");
    sheet->callback([options, status] { *status = run_sheet(*options); });
}

int run_sheet(const SheetOptions& options) {
    // The header's texts go into the key, whose reader has the same limit.
    for (const auto& [option, text] : {std::pair{"--title", &options.title}, std::pair{"--school", &options.school},
                                       std::pair{"--course", &options.course}, std::pair{"--date", &options.date}}) {
        check_length(*text, max_name_length, option);
        // Printed on every sheet: bytes that are no text would come out as U+FFFD.
        check_utf8(*text, option);
    }
    SheetJobOptions job;
    job.formats = parse_sheet_formats(options.formats);
    if (options.plan.empty()) {
        job.sections = resolve_sections(options.sections, generator_spec());
        job.count_per_section = options.count;
        job.difficulty = *difficulty_from_name(options.difficulty);
        job.points = parse_points(options.points, generator_spec());
    } else {
        SheetPlan plan = read_sheet_plan(options.plan, generator_spec());
        for (const SectionPlan& section : plan.sections) job.sections.push_back(section.selector);
        job.count_per_section = plan.count;
        job.difficulty = plan.difficulty;
        job.plan = std::move(plan.sections);
        job.points = std::move(plan.points);
    }
    job.seed = options.seed;
    if (!options.templates.empty()) job.templates = TemplateSet::from_directory(options.templates);
    if (job.formats.contains(SheetFormat::Pdf)) {
        const std::optional<TexEngines> engines = find_tex_engines();
        if (!engines) {
            throw Error("pdf needs pdflatex, which is not installed (scripts/install-deps --pdf installs TeX Live), "
                        "or leave pdf out of --formats");
        }
        for (const fs::path& stale : remove_stale_pdf_folders()) {
            std::cerr << fmt::format("qtutor: note: removed {}, which a killed run of pdflatex left\n", stale.string());
        }
        job.compile_pdf = [engines = *engines, &options](std::string_view latex, std::string_view file) {
            // A failed run's log is kept where the PDF would have gone; nothing else is written.
            const fs::path log = fs::path(options.out) / fs::path(file).replace_extension(".log");
            return compile_pdf(engines, latex, file, {std::chrono::seconds(options.pdf_timeout), log});
        };
        job.join_pdfs = [program = engines->pdflatex, &options](const std::vector<std::string>& pdfs, std::string_view file) {
            const fs::path log = fs::path(options.out) / fs::path(file).replace_extension(".log");
            return join_pdfs(program, pdfs, file, {std::chrono::seconds(options.pdf_timeout), log});
        };
    }
    const std::vector<Student> roster = options.students.empty() ? std::vector<Student>{} : read_roster(options.students, options.encoding);
    job.roster_name = options.students;
    job.header = SheetHeader{options.title, options.school, options.course, options.date};
    job.header.pictures = !options.no_pictures;
    job.header.exam = options.exam;
    job.header.rules.significant_figures = options.significant_figures;
    job.header.rules.angle_degrees = options.angle_tolerance;
    job.print.rationalize = options.rationalize;

    StagedSink sink(options.out, options.force, options.students);
    std::optional<Progress> progress;
    const std::size_t files =
        run_sheet_job(roster, job, sink, [&](std::size_t done, std::size_t total, std::string_view label) {
            if (!progress) progress.emplace(total, options.quiet);
            if (done > 0) progress->advance(label);
        });
    sink.commit();
    progress.value().done(fmt::format("wrote {} file(s) to {}", files, options.out));
    return 0;
}

} // namespace qtutor::cli
