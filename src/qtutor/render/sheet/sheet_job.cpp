#include "qtutor/render/sheet/sheet_job.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/base/random.hpp"
#include "qtutor/core/base/utf8.hpp"
#include "qtutor/core/generate/solved_exercises.hpp"
#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/render/picture/sheet_pictures.hpp"
#include "qtutor/render/sheet/moodle_xml.hpp"
#include "qtutor/render/text/file_name.hpp"

namespace qtutor {

namespace fs = std::filesystem;

namespace {

// Where a row's files go.
enum class Scope {
    PerVariant, // in each variant's folder: the worksheet and the answer key, or one page
    PerClass,   // one for the whole class
    PerRoster,  // one for the class, only with a roster (without one, the variant's own is it)
};

// Where a row's rendering runs. Only the caller writes through the sink; the
// two workers suit two cores: the LaTeX documents, the slowest to render, and
// the class's streamed files.
enum class Lane { caller, documents, streams };
constexpr std::size_t lane_count = 3;
constexpr std::size_t document_format_count = 3; // DocumentFormat's values

// A variant's worksheet and answer key in one DocumentFormat.
struct Documents {
    std::string worksheet;
    std::string answer_key;
};

// Each variant's compiled worksheets and answer keys, in roster order, kept for
// the class's PDFs to print, which are joined from them rather than typeset again.
struct CompiledPdfs {
    std::array<std::vector<std::string>, 2> documents; // by the row's files: worksheets, answer keys
};

// What every row's functions read.
struct Job {
    const SheetJobOptions& options;
    std::vector<std::string> pictures; // the SVG files each Markdown answer key links to
    CompiledPdfs* compiled;            // null when no class PDF is joined; written on the calling thread only
};

// A file of the class in the making: it gets the variants one by one, then is finished.
class ClassFile {
public:
    virtual ~ClassFile() = default;
    // On the row's lane; reads the variant only.
    virtual void add(const SheetVariant& variant) = 0;
    // On the calling thread, after the last variant.
    virtual void finish(SheetSink& sink) = 0;
};

struct FormatRow;
// Writes a variant's files of a per-variant row, made from its documents.
using WriteVariant = void (*)(const Job& job, const FormatRow& row, const SheetVariant& variant,
                              const Documents& documents, const fs::path& folder, SheetSink& sink);
// Opens the file of a class row.
using StartClassFile = std::unique_ptr<ClassFile> (*)(const Job& job, const FormatRow& row, SheetSink& sink);

struct FormatRow {
    SheetFormat format;
    std::string_view name; // as --formats names it
    Scope scope;
    std::array<std::string_view, 2> files; // per variant: worksheet, answer key (or one file, then ""); else the one file
    Lane lane;
    std::optional<DocumentFormat> document; // per variant: what the files are made from (none: the row renders its own)
    bool linked_pictures;    // the answer key links its pictures as SVG files beside it
    WriteVariant write;      // per variant
    StartClassFile start;    // per class or roster
};

Documents render_documents(const SheetJobOptions& o, const SheetVariant& variant, DocumentFormat format) {
    return {render_worksheet(o.header, variant, format, o.templates, o.print),
            render_answer_key(o.header, variant, format, o.templates, o.print)};
}

void write_text(const Job& job, const FormatRow& row, const SheetVariant& variant, const Documents& documents,
                const fs::path& folder, SheetSink& sink) {
    sink.write(folder / row.files[0], documents.worksheet);
    sink.write(folder / row.files[1], documents.answer_key);
    if (!row.linked_pictures || !job.options.header.pictures) return;
    for (const auto& [file, svg] : picture_files(variant)) {
        if (std::find(job.pictures.begin(), job.pictures.end(), file) == job.pictures.end()) {
            throw std::logic_error("picture " + file + " was not planned");
        }
        sink.write(folder / file, svg);
    }
}

void write_compiled(const Job& job, const FormatRow& row, const SheetVariant&, const Documents& documents,
                    const fs::path& folder, SheetSink& sink) {
    const std::array<const std::string*, 2> latex{&documents.worksheet, &documents.answer_key};
    for (std::size_t i = 0; i < latex.size(); ++i) {
        // Named with its folder, so that a failure says whose it is (and its log goes there).
        const fs::path file = folder / row.files[i];
        std::string pdf = job.options.compile_pdf(*latex[i], file.generic_string());
        sink.write(file, pdf);
        if (job.compiled) job.compiled->documents[i].push_back(std::move(pdf));
    }
}

// The practice page: rendered here, from the variant (no shared document).
void write_practice(const Job& job, const FormatRow& row, const SheetVariant& variant, const Documents&,
                    const fs::path& folder, SheetSink& sink) {
    const SheetJobOptions& o = job.options;
    sink.write(folder / row.files[0], render_practice_page(o.header, variant, o.templates, o.print));
}

// A class file that a writer streams a variant at a time: the JSON key, the Moodle bank.
template <class Writer>
class StreamedClassFile final : public ClassFile {
public:
    template <class... Args>
    explicit StreamedClassFile(std::unique_ptr<StreamedFile> file, Args&&... args)
        : m_file(std::move(file)), m_writer(m_file->stream(), std::forward<Args>(args)...) {}
    void add(const SheetVariant& variant) override { m_writer.add(variant); }
    void finish(SheetSink&) override {
        m_writer.finish();
        m_file->close();
    }

private:
    std::unique_ptr<StreamedFile> m_file;
    Writer m_writer;
};

std::unique_ptr<ClassFile> start_answer_key(const Job& job, const FormatRow& row, SheetSink& sink) {
    const SheetJobOptions& o = job.options;
    const SheetInfo info{o.header, o.seed, std::string(difficulty_name(o.difficulty)), o.sections,
                         o.count_per_section, o.plan};
    return std::make_unique<StreamedClassFile<AnswerKeyWriter>>(sink.open(row.files[0]), info, o.print);
}

std::unique_ptr<ClassFile> start_moodle_bank(const Job& job, const FormatRow& row, SheetSink& sink) {
    return std::make_unique<StreamedClassFile<MoodleXmlWriter>>(sink.open(row.files[0]), job.options.header,
                                                                job.options.print);
}

// The class's worksheets or answer keys in one PDF to print, joined from the
// variants' own PDFs (each padded to an even page count), so no page is typeset twice.
template <std::size_t document>
class JoinedPdfs final : public ClassFile {
public:
    JoinedPdfs(const Job& job, std::string_view file) : m_job(job), m_file(file) {}
    void add(const SheetVariant&) override {}
    void finish(SheetSink& sink) override {
        sink.write(m_file, m_job.options.join_pdfs(m_job.compiled->documents[document], m_file));
    }

private:
    const Job& m_job;
    std::string_view m_file;
};

template <std::size_t document>
std::unique_ptr<ClassFile> start_joined_pdfs(const Job& job, const FormatRow& row, SheetSink&) {
    return std::make_unique<JoinedPdfs<document>>(job, row.files[0]);
}

// The class key: every variant's final answers, for marking. Pdf compiles its LaTeX, once.
template <DocumentFormat format>
class ClassKeyFile final : public ClassFile {
public:
    ClassKeyFile(const SheetJobOptions& options, std::string_view file)
        : m_options(options), m_file(file), m_key(format, options.print) {}
    void add(const SheetVariant& variant) override { m_key.add(variant); }
    void finish(SheetSink& sink) override {
        const std::string text = m_key.render(m_options.header, m_options.templates);
        sink.write(m_file, format == DocumentFormat::Latex ? m_options.compile_pdf(text, m_file) : text);
    }

private:
    const SheetJobOptions& m_options;
    std::string_view m_file;
    ClassKey m_key;
};

template <DocumentFormat format>
std::unique_ptr<ClassFile> start_class_key(const Job& job, const FormatRow& row, SheetSink&) {
    return std::make_unique<ClassKeyFile<format>>(job.options, row.files[0]);
}

// One row per format and scope, in the order the files are listed, written and finished.
constexpr std::array<FormatRow, 11> format_rows{{
    // format, name, scope, files, lane, document, linked pictures, write (per variant), start (per class)
    {SheetFormat::Markdown, "md", Scope::PerVariant, {"worksheet.md", "answer-key.md"}, Lane::caller,
     DocumentFormat::Markdown, true, write_text, nullptr},
    {SheetFormat::Latex, "tex", Scope::PerVariant, {"worksheet.tex", "answer-key.tex"}, Lane::documents,
     DocumentFormat::Latex, false, write_text, nullptr},
    {SheetFormat::Pdf, "pdf", Scope::PerVariant, {"worksheet.pdf", "answer-key.pdf"}, Lane::documents,
     DocumentFormat::Latex, false, write_compiled, nullptr},
    {SheetFormat::Json, "json", Scope::PerClass, {"answer-key.json", ""}, Lane::streams, std::nullopt, false,
     nullptr, start_answer_key},
    {SheetFormat::Html, "html", Scope::PerVariant, {"worksheet.html", "answer-key.html"}, Lane::caller,
     DocumentFormat::Html, false, write_text, nullptr},
    {SheetFormat::Moodle, "moodle", Scope::PerClass, {"moodle.xml", ""}, Lane::streams, std::nullopt, false,
     nullptr, start_moodle_bank},
    {SheetFormat::Practice, "practice", Scope::PerVariant, {"practice.html", ""}, Lane::caller, std::nullopt, false,
     write_practice, nullptr},
    {SheetFormat::Pdf, "pdf", Scope::PerRoster, {"worksheets.pdf", ""}, Lane::caller, std::nullopt, false,
     nullptr, start_joined_pdfs<0>},
    {SheetFormat::Pdf, "pdf", Scope::PerRoster, {"answer-keys.pdf", ""}, Lane::caller, std::nullopt, false,
     nullptr, start_joined_pdfs<1>},
    {SheetFormat::Markdown, "md", Scope::PerClass, {"class-key.md", ""}, Lane::caller, std::nullopt, false,
     nullptr, start_class_key<DocumentFormat::Markdown>},
    {SheetFormat::Pdf, "pdf", Scope::PerClass, {"class-key.pdf", ""}, Lane::caller, std::nullopt, false,
     nullptr, start_class_key<DocumentFormat::Latex>},
}};

constexpr bool every_format_has_a_row() {
    for (int f = 0; f <= static_cast<int>(SheetFormat::Practice); ++f) {
        if (std::none_of(format_rows.begin(), format_rows.end(),
                         [f](const FormatRow& row) { return static_cast<int>(row.format) == f; })) {
            return false;
        }
    }
    return true;
}
static_assert(every_format_has_a_row(), "every SheetFormat needs a row in format_rows");

// A per-variant row writes files (made from a document, or its own), a class row
// starts its file. A document is rendered once a variant, so the rows made from it
// share a lane; a row without one renders on the calling thread.
constexpr bool rows_are_well_formed() {
    for (const FormatRow& a : format_rows) {
        const bool variant_row = a.write != nullptr && a.start == nullptr && (a.document.has_value() || a.lane == Lane::caller);
        const bool class_row = a.write == nullptr && a.start != nullptr && !a.document.has_value();
        if (a.scope == Scope::PerVariant ? !variant_row : !class_row) return false;
        for (const FormatRow& b : format_rows) {
            if (a.scope == Scope::PerVariant && b.scope == Scope::PerVariant && a.document && a.document == b.document &&
                a.lane != b.lane) {
                return false;
            }
        }
    }
    return true;
}
#ifndef QTUTOR_NULL_SANITIZER // see CMakeLists.txt
static_assert(rows_are_well_formed(), "per-variant rows write documents, class rows start a file; "
                                      "rows of one document share a lane");
#endif

// What a variant is made from and where its files go.
struct VariantPlan {
    std::optional<Student> student;
    fs::path folder; // empty for the anonymous sheet
    std::uint64_t seed;
};

std::vector<VariantPlan> plan_variants(const std::vector<Student>& roster, const SheetJobOptions& options) {
    if (roster.empty()) return {VariantPlan{std::nullopt, {}, options.seed}};
    std::vector<VariantPlan> plans;
    // By the folder's name in lower case: on a file system that ignores case
    // (macOS, Windows) 'Ann' and 'ann' are one folder, and so are 'Émile' and 'émile'.
    std::map<std::u32string, std::string> id_of_folder;
    for (const Student& student : roster) {
        const std::string folder = safe_file_name(student.id);
        const auto [it, inserted] = id_of_folder.emplace(case_folded(folder), student.id);
        if (!inserted) {
            const std::string other = safe_file_name(it->second);
            throw Error(fmt::format("{}: student ids '{}' and '{}' would share the folder '{}'{}", options.roster_name,
                                    it->second, student.id, folder,
                                    other == folder ? "" : " where file names ignore case (macOS, Windows)"));
        }
        plans.push_back({student, folder, derive_seed(options.seed, student.id)});
    }
    return plans;
}

// A row of this run, with its class file once started.
struct RowRun {
    const FormatRow* row;
    std::unique_ptr<ClassFile> file;
};

// One variant's documents, by DocumentFormat, each rendered once for all its rows.
using VariantDocuments = std::array<std::optional<Documents>, document_format_count>;

// The lane's work for a variant, rows in table order: the documents not yet
// rendered, and the class files' share.
void run_lane(Lane lane, const Job& job, const SheetVariant& variant, const std::vector<RowRun>& runs,
              VariantDocuments& documents) {
    for (const RowRun& run : runs) {
        if (run.row->lane != lane) continue;
        if (run.file) {
            run.file->add(variant);
            continue;
        }
        if (!run.row->document) continue;
        auto& slot = documents[static_cast<std::size_t>(*run.row->document)];
        if (!slot) slot = render_documents(job.options, variant, *run.row->document);
    }
}

// Waits for a lane's work once; rethrows what it threw.
void wait(std::future<void>& lane) {
    if (lane.valid()) lane.get();
}

// Renders and writes one variant's files; runs the other lanes beside the caller.
void make_variant(const Job& job, const VariantPlan& plan, const SheetVariant& variant,
                  const std::vector<RowRun>& runs, SheetSink& sink) {
    VariantDocuments documents;
    // Declared after what they read, so that leaving early (an error) waits for them first.
    std::array<std::future<void>, lane_count> lanes;
    const auto policy = job.options.threads == SheetThreads::parallel ? std::launch::async : std::launch::deferred;
    for (const Lane lane : {Lane::documents, Lane::streams}) {
        if (std::any_of(runs.begin(), runs.end(), [lane](const RowRun& run) { return run.row->lane == lane; })) {
            lanes[static_cast<std::size_t>(lane)] =
                std::async(policy, [&, lane] { run_lane(lane, job, variant, runs, documents); });
        }
    }
    for (const RowRun& run : runs) {
        const FormatRow& row = *run.row;
        if (row.scope != Scope::PerVariant) continue;
        if (!row.document) {
            row.write(job, row, variant, Documents{}, plan.folder, sink);
            continue;
        }
        auto& slot = documents[static_cast<std::size_t>(*row.document)];
        if (row.lane == Lane::caller) {
            if (!slot) slot = render_documents(job.options, variant, *row.document);
        } else {
            wait(lanes[static_cast<std::size_t>(row.lane)]);
        }
        row.write(job, row, variant, *slot, plan.folder, sink);
    }
    for (auto& lane : lanes) wait(lane);
    run_lane(Lane::caller, job, variant, runs, documents);
}

} // namespace

std::set<SheetFormat> parse_sheet_formats(const std::vector<std::string>& names) {
    std::set<SheetFormat> formats;
    for (const auto& name : names) {
        const auto row = std::find_if(format_rows.begin(), format_rows.end(),
                                      [&](const FormatRow& r) { return r.name == name; });
        if (row == format_rows.end()) {
            std::vector<std::string_view> known;
            for (const FormatRow& r : format_rows) {
                if (std::find(known.begin(), known.end(), r.name) == known.end()) known.push_back(r.name);
            }
            throw Error(fmt::format("unknown format '{}' (use {})", name, fmt::join(known, ", ")));
        }
        formats.insert(row->format);
    }
    return formats;
}

std::vector<SectionPlan> planned_sections(const SheetJobOptions& options) {
    if (!options.plan.empty()) return options.plan;
    return uniform_plan(options.sections, options.count_per_section, options.difficulty);
}

std::size_t run_sheet_job(const std::vector<Student>& roster, const SheetJobOptions& options, SheetSink& sink,
                          const SheetProgress& progress) {
    const std::vector<SectionPlan> sections = planned_sections(options);
    if (options.formats.contains(SheetFormat::Pdf) && (!options.compile_pdf || (!roster.empty() && !options.join_pdfs))) {
        throw std::invalid_argument("run_sheet_job: pdf needs compile_pdf, and with a roster join_pdfs");
    }
    // Before any work: nothing is written when practice pages cannot be.
    if (options.formats.contains(SheetFormat::Practice) && !practice_pages_available()) {
        throw Error(practice_pages_unavailable);
    }
    const GeneratorSpec& spec = generator_spec();
    if (options.formats.contains(SheetFormat::Moodle)) {
        if (const auto kind_points = unsplittable_points(options.points, sections, spec)) {
            const AnswerShape shape = kind_info(kind_points->first).answer;
            throw Error(fmt::format("--points: a {} exercise worth {} does not split into whole points over the {} "
                                    "answer boxes of its Moodle question; give it a multiple of {}",
                                    kind_info(kind_points->first).name, kind_points->second, answer_value_count(shape),
                                    component_points_unit(shape)));
        }
    }
    const std::vector<VariantPlan> plans = plan_variants(roster, options);
    std::vector<RowRun> runs;
    for (const FormatRow& row : format_rows) {
        if (options.formats.contains(row.format) && (row.scope != Scope::PerRoster || !roster.empty())) {
            runs.push_back({&row, nullptr});
        }
    }
    const bool linked_pictures = options.header.pictures && std::any_of(runs.begin(), runs.end(), [](const RowRun& r) {
                                     return r.row->linked_pictures;
                                 });
    CompiledPdfs compiled;
    const bool joins_pdfs = options.formats.contains(SheetFormat::Pdf) && !roster.empty(); // the PerRoster pdf rows
    const Job job{options,
                  linked_pictures ? planned_picture_files(sections, spec)
                                  : std::vector<std::string>{},
                  joins_pdfs ? &compiled : nullptr};

    // Before any work, so that nothing is lost; a variant at a time (a roster's
    // list of files is not kept). The pictures have the same names in every variant.
    std::size_t file_count = 0;
    for (const VariantPlan& plan : plans) {
        std::vector<fs::path> files;
        for (const RowRun& run : runs) {
            if (run.row->scope == Scope::PerVariant) {
                for (const std::string_view file : run.row->files) {
                    if (!file.empty()) files.push_back(plan.folder / file);
                }
            }
        }
        for (const std::string& picture : job.pictures) files.push_back(plan.folder / picture);
        sink.reserve(files);
        file_count += files.size();
    }
    std::vector<fs::path> class_files;
    for (const RowRun& run : runs) {
        if (run.row->scope != Scope::PerVariant) class_files.emplace_back(run.row->files[0]);
    }
    sink.reserve(class_files);
    file_count += class_files.size();

    for (RowRun& run : runs) {
        if (run.row->start) run.file = run.row->start(job, *run.row, sink);
    }
    if (progress) progress(0, plans.size(), "");
    std::size_t done = 0;
    for (const VariantPlan& plan : plans) {
        SheetVariant variant{
            plan.student, plan.seed,
            solved_exercises(sections, spec, plan.seed)};
        for (SolvedExercise& item : variant.items) item.points = options.points.points_for(item.exercise.problem.kind, item.points);
        make_variant(job, plan, variant, runs, sink);
        if (progress) progress(++done, plans.size(), plan.student ? plan.student->id : "sheet");
    }
    for (RowRun& run : runs) {
        if (run.file) run.file->finish(sink);
    }
    return file_count;
}

} // namespace qtutor
