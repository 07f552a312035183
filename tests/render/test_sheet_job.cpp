// The sheet use case as a library function, through a sink that keeps the
// files in memory: no disk, no child process (a fake PDF compiler).
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/base/random.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/render/sheet/sheet_job.hpp"
#include "qtutor/render/sheet/sheet_sink.hpp"
#include "render/sheet_fixtures.hpp"

using namespace qtutor;
using qtutor::testing::make_variant;
using qtutor::testing::sample_header;

namespace {

const std::vector<Student> two_students{{"s1", "Ana"}, {"s2", "Wei"}};

SheetJobOptions options_for(std::set<SheetFormat> formats, std::vector<std::string> section_names = {"all"}) {
    SheetJobOptions options;
    options.formats = std::move(formats);
    options.sections = resolve_sections(section_names, generator_spec());
    options.seed = 7;
    options.header = sample_header();
    return options;
}

// Stands for pdflatex: the "PDF" names its file and holds the LaTeX text.
std::string fake_pdf(std::string_view latex, std::string_view file) {
    return "%PDF " + std::string(file) + "\n" + std::string(latex);
}

// Stands for the joiner: the parts one after the other, behind a line naming the file.
std::string fake_join(const std::vector<std::string>& pdfs, std::string_view file) {
    std::string out = "%JOINED " + std::string(file) + "\n";
    for (const std::string& pdf : pdfs) out += pdf;
    return out;
}

std::set<std::string> names_of(const std::map<std::string, std::string>& files) {
    std::set<std::string> names;
    for (const auto& [name, bytes] : files) names.insert(name);
    return names;
}

} // namespace

TEST(SheetJob, TwoStudentsInMarkdownAndJsonGetTheirFilesAndTheClassKey) {
    MemorySheetSink sink;
    const std::size_t count = run_sheet_job(two_students, options_for({SheetFormat::Markdown, SheetFormat::Json}), sink);
    std::set<std::string> expected{"answer-key.json", "class-key.md"};
    for (const std::string student : {"s1", "s2"}) {
        expected.insert({student + "/worksheet.md", student + "/answer-key.md"});
        for (const std::string picture : {"exponential", "matrix", "rotate", "rotation"}) {
            for (const std::string n : {"1", "2"}) expected.insert(student + "/pictures/" + picture + "-" + n + ".svg");
        }
    }
    EXPECT_EQ(names_of(sink.files()), expected);
    EXPECT_EQ(count, expected.size());
    // Every file was reserved before the work, a variant at a time, the class's last.
    ASSERT_EQ(sink.reserved().size(), expected.size());
    EXPECT_EQ(std::set<std::string>(sink.reserved().begin(), sink.reserved().end()), expected);
    EXPECT_EQ(sink.reserved().front(), "s1/worksheet.md");
    EXPECT_EQ(sink.reserved().back(), "class-key.md");

    // The documents are those of the student's seed, and the key holds both variants.
    const SheetVariant s2 = make_variant(Difficulty::Medium, derive_seed(7, "s2"), 2, two_students[1]);
    EXPECT_EQ(sink.files().at("s2/answer-key.md"),
              render_answer_key(sample_header(), s2, DocumentFormat::Markdown, TemplateSet::built_in()));
    const nlohmann::json key = nlohmann::json::parse(sink.files().at("answer-key.json"));
    ASSERT_EQ(key.at("variants").size(), 2U);
    EXPECT_EQ(key.at("variants")[1].at("student").at("id"), "s2");
}

TEST(SheetJob, SequentialWritesTheSameBytesAsParallel) {
    const std::vector<Student> roster{{"a", "A"}, {"b", "B"}, {"c", "C"}};
    SheetJobOptions options = options_for({SheetFormat::Markdown, SheetFormat::Latex, SheetFormat::Pdf,
                                           SheetFormat::Json, SheetFormat::Html, SheetFormat::Moodle},
                                          {"product", "rotate", "matrix"});
    options.compile_pdf = fake_pdf;
    options.join_pdfs = fake_join;
    MemorySheetSink parallel;
    run_sheet_job(roster, options, parallel);
    options.threads = SheetThreads::sequential;
    MemorySheetSink sequential;
    run_sheet_job(roster, options, sequential);
    EXPECT_EQ(parallel.files(), sequential.files());
    EXPECT_EQ(parallel.reserved(), sequential.reserved());
}

TEST(SheetJob, PdfIsTheLatexThroughTheCallersCompiler) {
    SheetJobOptions options = options_for({SheetFormat::Latex, SheetFormat::Pdf}, {"norm"});
    int compiles = 0;
    options.compile_pdf = [&](std::string_view latex, std::string_view file) {
        ++compiles;
        return fake_pdf(latex, file);
    };
    options.join_pdfs = fake_join;
    MemorySheetSink with_roster;
    run_sheet_job(two_students, options, with_roster);
    const auto& files = with_roster.files();
    EXPECT_EQ(files.at("s1/worksheet.pdf"), fake_pdf(files.at("s1/worksheet.tex"), "s1/worksheet.pdf"));
    EXPECT_EQ(files.at("s2/answer-key.pdf"), fake_pdf(files.at("s2/answer-key.tex"), "s2/answer-key.pdf"));
    // The class's PDFs to print are the students' own PDFs joined in roster order,
    // not typeset again: one compile per student's document and one for the class key.
    EXPECT_EQ(files.at("worksheets.pdf"),
              fake_join({files.at("s1/worksheet.pdf"), files.at("s2/worksheet.pdf")}, "worksheets.pdf"));
    EXPECT_EQ(files.at("answer-keys.pdf"),
              fake_join({files.at("s1/answer-key.pdf"), files.at("s2/answer-key.pdf")}, "answer-keys.pdf"));
    EXPECT_EQ(compiles, 2 * 2 + 1);
    ASSERT_TRUE(files.contains("class-key.pdf"));
    EXPECT_TRUE(files.at("class-key.pdf").starts_with("%PDF class-key.pdf\n"));
    EXPECT_NE(files.at("class-key.pdf").find("\\section*{ s2 Wei }"), std::string::npos);

    // Without a roster the sheet's own PDFs are the ones to print; the class key has the one variant.
    options.join_pdfs = nullptr;
    MemorySheetSink alone;
    run_sheet_job({}, options, alone);
    EXPECT_EQ(names_of(alone.files()), (std::set<std::string>{"answer-key.pdf", "answer-key.tex", "class-key.pdf",
                                                               "worksheet.pdf", "worksheet.tex"}));
    EXPECT_NE(alone.files().at("class-key.pdf").find("\\section*{ The sheet }"), std::string::npos);

    MemorySheetSink without_joiner;
    EXPECT_THROW(run_sheet_job(two_students, options, without_joiner), std::invalid_argument);
    options.compile_pdf = nullptr;
    MemorySheetSink without_compiler;
    EXPECT_THROW(run_sheet_job({}, options, without_compiler), std::invalid_argument);
}

TEST(SheetJob, IdsThatWouldShareAFolderAreRefusedBeforeAnyWork) {
    SheetJobOptions options = options_for({SheetFormat::Markdown});
    options.roster_name = "class.csv";
    MemorySheetSink sink;
    try {
        run_sheet_job({{"a/b", "Ana"}, {"a_b", "Wei"}}, options, sink);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), "class.csv: student ids 'a/b' and 'a_b' would share the folder 'a_b'");
    }
    EXPECT_TRUE(sink.reserved().empty());
    EXPECT_TRUE(sink.files().empty());
}

TEST(SheetJob, ReportsProgressAfterEachVariant) {
    std::vector<std::string> calls;
    MemorySheetSink sink;
    run_sheet_job(two_students, options_for({SheetFormat::Json}, {"norm"}), sink,
                  [&](std::size_t done, std::size_t total, std::string_view label) {
                      calls.push_back(std::to_string(done) + "/" + std::to_string(total) + " " + std::string(label));
                  });
    EXPECT_EQ(calls, (std::vector<std::string>{"0/2 ", "1/2 s1", "2/2 s2"}));
    calls.clear();
    run_sheet_job({}, options_for({}, {"norm"}), sink, [&](std::size_t done, std::size_t total, std::string_view label) {
        calls.push_back(std::to_string(done) + "/" + std::to_string(total) + " " + std::string(label));
    });
    EXPECT_EQ(calls, (std::vector<std::string>{"0/1 ", "1/1 sheet"}));
}

TEST(SheetJob, FormatNamesComeFromTheTable) {
    EXPECT_EQ(parse_sheet_formats({"moodle", "md", "md"}), (std::set<SheetFormat>{SheetFormat::Markdown, SheetFormat::Moodle}));
    try {
        (void)parse_sheet_formats({"md", "docx"});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), "unknown format 'docx' (use md, tex, pdf, json, html, moodle, practice)");
    }
}

// The practice page: one file per variant, beside the others, with each exercise's key item
// (as the JSON key holds it, the same bytes once parsed) and no < inside its JSON blocks.
TEST(SheetJob, PracticeWritesOnePagePerVariantWithTheKeysItems) {
    if (!practice_pages_available()) GTEST_SKIP() << practice_pages_unavailable;
    SheetJobOptions options = options_for({SheetFormat::Practice, SheetFormat::Json}, {"norm", "product"});
    options.header.title = "A <b>title</b> & </script>";
    MemorySheetSink sink;
    const std::size_t count = run_sheet_job(two_students, options, sink);
    const std::set<std::string> expected{"answer-key.json", "s1/practice.html", "s2/practice.html"};
    EXPECT_EQ(names_of(sink.files()), expected);
    EXPECT_EQ(count, expected.size());
    const nlohmann::json key = nlohmann::json::parse(sink.files().at("answer-key.json"));
    for (std::size_t v = 0; v < 2; ++v) {
        const std::string& page = sink.files().at(std::string(v == 0 ? "s1" : "s2") + "/practice.html");
        EXPECT_EQ(page.find("<b>title"), std::string::npos);
        EXPECT_NE(page.find("data-storage-key=\"qtutor-practice:A &lt;b&gt;title&lt;/b&gt; &amp; &lt;/script&gt;:s"),
                  std::string::npos);
        const std::string open = "<script type=\"application/json\" data-role=\"item\">";
        std::size_t at = 0;
        std::size_t items = 0;
        for (const nlohmann::json& item : key.at("variants")[v].at("items")) {
            at = page.find(open, at);
            ASSERT_NE(at, std::string::npos) << item.at("id");
            const std::size_t start = at + open.size();
            const std::size_t end = page.find("</script>", start);
            const std::string text = page.substr(start, end - start);
            EXPECT_EQ(text.find('<'), std::string::npos);
            EXPECT_EQ(nlohmann::json::parse(text), item);
            EXPECT_NE(page.rfind("<article class=\"exercise\" id=\"exercise-" + std::to_string(items + 1) +
                                     "\" data-id=\"" + item.at("id").get<std::string>() + "\"",
                                 at),
                      std::string::npos);
            at = end;
            ++items;
        }
        EXPECT_EQ(items, 4U);
        EXPECT_EQ(page.find(open, at), std::string::npos);
    }
}
