// `qtutor sheet` as a teacher runs it: the real binary, the files it writes.
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/render/key/policy_text.hpp"
#include "qtutor/render/sheet/sheet_job.hpp"
#include "qtutor/render/text/markdown_text.hpp"
#include "support/answer_key_schema.hpp"
#include "support/required_tool.hpp"
#include "support/run_process.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using qtutor::testing::ProcessResult;
using qtutor::testing::run_process;

namespace {

const std::string hostile_name = R"(O'Brien & Co. \input{x} $50 #1 50% ~_^{})";

// A folder that does not exist yet, in a scratch folder of this test process.
fs::path fresh_folder(const std::string& name) { return qtutor::testing::scratch_folder("sheet-" + name) / "out"; }

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

ProcessResult sheet(std::vector<std::string> args, const std::vector<std::string>& environment = {}) {
    args.insert(args.begin(), "sheet");
    args.push_back("--quiet");
    return run_process(QTUTOR_BINARY, args, {}, environment);
}

// Every file below the folder, by relative path, with its content; not the
// set's manifest (.qtutor-set), which OutputFiles writes, not the sheet job.
std::map<std::string, std::string> tree(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (e.is_regular_file() && e.path().filename() != ".qtutor-set") files[fs::relative(e.path(), dir).string()] = read_file(e.path());
    }
    return files;
}

fs::path write_roster(const std::string& name, const std::string& text) {
    const fs::path p = qtutor::testing::scratch_folder("roster-" + name) / "roster.csv";
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

bool have_program(const std::string& name) {
    return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

} // namespace

TEST(SheetCommand, WritesTheFilesOfOneSheet) {
    const fs::path out = fresh_folder("one");
    const auto r = sheet({"--out", out.string(), "--seed", "7"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto files = tree(out);
    std::set<std::string> names;
    for (const auto& [name, text] : files) names.insert(name);
    // The Markdown key's pictures of the rotation sections' exercises (two each) come along.
    EXPECT_EQ(names, (std::set<std::string>{"answer-key.json", "answer-key.md", "answer-key.tex", "class-key.md", "worksheet.md",
                                            "worksheet.tex", "pictures/exponential-1.svg", "pictures/exponential-2.svg",
                                            "pictures/matrix-1.svg", "pictures/matrix-2.svg", "pictures/rotate-1.svg",
                                            "pictures/rotate-2.svg", "pictures/rotation-1.svg",
                                            "pictures/rotation-2.svg"}));
}

TEST(SheetCommand, SameSeedGivesByteIdenticalFiles) {
    const fs::path a = fresh_folder("same-a");
    const fs::path b = fresh_folder("same-b");
    const fs::path roster = write_roster("same", "id,name\ns1,Ana\ns2,Wei\n");
    ASSERT_EQ(sheet({"--out", a.string(), "--seed", "42", "--students", roster.string()}).status, 0);
    ASSERT_EQ(sheet({"--out", b.string(), "--seed", "42", "--students", roster.string()}).status, 0);
    const auto ta = tree(a);
    ASSERT_EQ(ta.size(), 26U); // 2 students × (4 documents + 8 pictures) + the JSON key
    EXPECT_EQ(ta, tree(b));
}

// The command is the library's sheet job: the files on disk are the bytes the
// job gives a sink in memory for the same options.
TEST(SheetCommand, WritesWhatTheSheetJobMakes) {
    const fs::path out = fresh_folder("job");
    const fs::path roster = write_roster("job", "id,name\ns1,Ana\ns2,Wei\n");
    ASSERT_EQ(sheet({"--out", out.string(), "--students", roster.string(), "--formats", "md,json", "--seed", "5",
                     "--sections", "norm,rotate", "--count", "1", "--school", "Ünï"})
                  .status,
              0);
    qtutor::SheetJobOptions options;
    options.formats = {qtutor::SheetFormat::Markdown, qtutor::SheetFormat::Json};
    options.sections = qtutor::resolve_sections({"norm", "rotate"}, qtutor::generator_spec());
    options.count_per_section = 1;
    options.seed = 5;
    options.header = qtutor::SheetHeader{"Quaternions: homework", "Ünï", "", ""};
    qtutor::MemorySheetSink sink;
    // 2 students × (2 documents + 1 picture) + the key
    EXPECT_EQ(qtutor::run_sheet_job({{"s1", "Ana"}, {"s2", "Wei"}}, options, sink), 8U);
    EXPECT_EQ(tree(out), sink.files());
}

TEST(SheetCommand, SeedsAndStudentsGetDifferentExercises) {
    const fs::path a = fresh_folder("seed-a");
    const fs::path b = fresh_folder("seed-b");
    const fs::path roster = write_roster("differ", "id,name\ns1,Ana\ns2,Wei\n");
    ASSERT_EQ(sheet({"--out", a.string(), "--seed", "1", "--students", roster.string()}).status, 0);
    ASSERT_EQ(sheet({"--out", b.string(), "--seed", "2", "--students", roster.string()}).status, 0);
    EXPECT_NE(read_file(a / "s1/worksheet.md"), read_file(b / "s1/worksheet.md"));
    EXPECT_NE(read_file(a / "s1/worksheet.md"), read_file(a / "s2/worksheet.md"));
    const json key = json::parse(read_file(a / "answer-key.json"));
    ASSERT_EQ(key["variants"].size(), 2U);
    EXPECT_NE(key["variants"][0]["items"][0]["parameters"], key["variants"][1]["items"][0]["parameters"]);
}

TEST(SheetCommand, AllSectionsCoverEveryKind) {
    const fs::path out = fresh_folder("kinds");
    // `all` and the optional sections (units, compose, from-matrix, axis-angle), which it leaves out.
    ASSERT_EQ(sheet({"--out", out.string(), "--sections", "all,units,compose,from-matrix,axis-angle", "--count", "2", "--formats", "json"}).status, 0);
    const json key = json::parse(read_file(out / "answer-key.json"));
    std::set<std::string> kinds;
    for (const auto& item : key["variants"][0]["items"]) kinds.insert(item["kind"].get<std::string>());
    for (const auto& info : qtutor::all_kinds()) EXPECT_TRUE(kinds.contains(std::string(info.name))) << info.name;
}

TEST(SheetCommand, AnswerKeyValidatesAgainstItsSchema) {
    const fs::path out = fresh_folder("schema");
    const fs::path roster = write_roster("schema", "id,name\ns1,Ana\ns2,\"" + std::string("Wei \"\"W\"\" Chen") + "\"\n");
    ASSERT_EQ(sheet({"--out", out.string(), "--students", roster.string(), "--formats", "json", "--difficulty", "hard"})
                  .status,
              0);
    const json key = json::parse(read_file(out / "answer-key.json"));
    EXPECT_EQ(qtutor::testing::answer_key_schema_errors(key), 0U);
    EXPECT_EQ(key["variants"][1]["student"]["name"], "Wei \"W\" Chen");
}

// The key's answers are what `qtutor solve` says for the same operands.
TEST(SheetCommand, EveryKeyAnswerEqualsAFreshSolve) {
    const fs::path out = fresh_folder("fresh");
    for (const char* difficulty : {"easy", "hard"}) {
        ASSERT_EQ(sheet({"--out", out.string(), "--formats", "json", "--difficulty", difficulty, "--force"}).status, 0);
        const json key = json::parse(read_file(out / "answer-key.json"));
        for (const auto& item : key["variants"][0]["items"]) {
            std::vector<std::string> args{"solve", item["kind"].get<std::string>()};
            for (const auto& operand : item["parameters"]["operands"]) args.push_back(operand.get<std::string>());
            args.insert(args.end(), {"--format", "json"});
            const auto r = run_process(QTUTOR_BINARY, args);
            ASSERT_EQ(r.status, 0) << item["id"] << ": " << r.err;
            const json fresh = json::parse(r.out);
            EXPECT_EQ(fresh["answer"]["exact"], item["answer"]["exact"]) << item["id"];
            EXPECT_EQ(fresh["answer"]["value"], item["answer"]["value"]) << item["id"];
            EXPECT_EQ(fresh["steps"], item["steps"]) << item["id"];
        }
    }
}

TEST(SheetCommand, HostileNamesComeOutAsWritten) {
    const fs::path out = fresh_folder("hostile");
    const fs::path roster = write_roster("hostile", "id,name\n\"../x y\",\"" + hostile_name + "\"\n");
    std::vector<std::string> args{"--out", out.string(), "--students", roster.string(), "--title", hostile_name,
                                  "--sections", "norm,product", "--count", "1"};
    const bool pdf = have_program("pdflatex");
    QTUTOR_REQUIRE_TOOL(pdf, "pdflatex");
    if (pdf) args.insert(args.end(), {"--formats", "md,tex,pdf,json"});
    const auto r = sheet(args);
    ASSERT_EQ(r.status, 0) << r.err;
    // The id became a safe folder name inside the output folder.
    ASSERT_TRUE(fs::exists(out / ".._x_y/worksheet.tex") || fs::exists(out / "_.._x_y/worksheet.tex"))
        << "folders: " << [&] {
               std::string s;
               for (const auto& e : fs::directory_iterator(out)) s += e.path().filename().string() + " ";
               return s;
           }();
    const fs::path folder = fs::exists(out / "_.._x_y") ? out / "_.._x_y" : out / ".._x_y";
    const std::string tex = read_file(folder / "worksheet.tex");
    EXPECT_EQ(tex.find("\\input{x}"), std::string::npos) << "an unescaped \\input survived";
    EXPECT_NE(tex.find("\\textbackslash{}input\\{x\\}"), std::string::npos);
    EXPECT_NE(tex.find("\\$50 \\#1 50\\%"), std::string::npos);
    const std::string md = read_file(folder / "worksheet.md");
    EXPECT_NE(md.find("\\\\input{x} \\$50"), std::string::npos) << md.substr(0, 400);
    EXPECT_NE(md.find("\\_"), std::string::npos);
    if (pdf) {
        EXPECT_TRUE(fs::exists(folder / "worksheet.pdf"));
        EXPECT_TRUE(fs::exists(out / "worksheets.pdf"));
        QTUTOR_REQUIRE_TOOL(have_program("pdftotext"), "pdftotext");
        {
            const auto text = run_process("/usr/bin/pdftotext", {(folder / "worksheet.pdf").string(), "-"});
            EXPECT_NE(text.out.find(hostile_name), std::string::npos)
                << text.out.substr(0, 600);
        }
    }
}

namespace {

// pdfinfo's page count of a PDF, or -1.
int page_count(const fs::path& pdf) {
    const auto info = run_process("/usr/bin/pdfinfo", {pdf.string()});
    const std::size_t at = info.out.find("Pages:");
    return at == std::string::npos ? -1 : std::stoi(info.out.substr(at + 6));
}

// The text of each page of a PDF (pdftotext ends every page with a form feed).
std::vector<std::string> page_texts(const fs::path& pdf) {
    const std::string text = run_process("/usr/bin/pdftotext", {pdf.string(), "-"}).out;
    std::vector<std::string> pages;
    std::size_t from = 0;
    for (std::size_t ff = text.find('\f'); ff != std::string::npos; ff = text.find('\f', from)) {
        pages.push_back(text.substr(from, ff - from));
        from = ff + 1;
    }
    return pages;
}

std::string without_spaces(std::string text) {
    std::erase_if(text, [](unsigned char c) { return std::isspace(c) != 0; });
    return text;
}

} // namespace

// One real class in PDF (pdflatex twice per student, once to join each class
// file, once for the class key), and one student with a one-page sheet as an exam.
TEST(SheetCommand, ClassPdfsPadEachStudentToAnEvenPageCountAndTheClassKeyHasEveryAnswer) {
    QTUTOR_REQUIRE_TOOL(have_program("pdflatex"), "pdflatex");
    QTUTOR_REQUIRE_TOOL(have_program("pdfinfo") && have_program("pdftotext"), "pdfinfo and pdftotext");
    const fs::path out = fresh_folder("class-pdfs");
    const fs::path roster = write_roster("class-pdfs", "id,name\ns01,Ana García\ns02,Wei Chen\ns03,Seán O'Brien\ns04,Zoë Müller\n");
    const auto r = sheet({"--out", out.string(), "--students", roster.string(), "--sections", "norm,product,rotation,matrix",
                          "--count", "1", "--seed", "7", "--formats", "md,pdf,json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const json key = json::parse(read_file(out / "answer-key.json"));
    const auto& variants = key.at("variants");
    ASSERT_EQ(variants.size(), 4U);

    for (const std::string document : {"worksheet", "answer-key"}) {
        SCOPED_TRACE(document);
        const std::vector<std::string> pages = page_texts(out / (document + "s.pdf"));
        std::size_t expected = 0;
        bool some_odd = false;
        for (const auto& variant : variants) {
            const std::string id = variant.at("student").at("id");
            const int own = page_count(out / id / (document + ".pdf"));
            ASSERT_GT(own, 0);
            some_odd = some_odd || own % 2 == 1;
            // Each student starts on an odd page of the whole: the front of a sheet.
            ASSERT_LT(expected, pages.size());
            EXPECT_NE(pages[expected].find(variant.at("student").at("name").get<std::string>()), std::string::npos)
                << id << " on page " << expected + 1;
            if (own % 2 == 1) {
                EXPECT_EQ(without_spaces(pages[expected + static_cast<std::size_t>(own)]), "") << "after " << id;
            }
            expected += static_cast<std::size_t>(own + own % 2);
        }
        EXPECT_EQ(page_count(out / (document + "s.pdf")), static_cast<int>(expected));
        EXPECT_EQ(pages.size(), expected);
        if (document == "answer-key") {
            EXPECT_TRUE(some_odd) << "no key to pad: the test shows nothing";
        }
    }
    // Not an exam: the worksheets print the sections' rules.
    EXPECT_NE(page_texts(out / "worksheets.pdf")[0].find("are different quantities"), std::string::npos);

    // The class key: every student and item, the answer as answer.latex of the JSON key.
    const std::string md = read_file(out / "class-key.md");
    const std::string pdf_text = without_spaces(run_process("/usr/bin/pdftotext", {(out / "class-key.pdf").string(), "-"}).out);
    std::size_t md_at = 0;
    std::size_t pdf_at = 0;
    for (const auto& variant : variants) {
        const std::string id = variant.at("student").at("id");
        const std::string name = variant.at("student").at("name");
        std::string md_name; // Markdown escapes ' (pandoc would curl it)
        for (const char c : name) md_name += c == '\'' ? std::string("\\'") : std::string(1, c);
        md_at = md.find("## " + id + " " + md_name + "\n", md_at);
        ASSERT_NE(md_at, std::string::npos) << id << "\n" << md;
        pdf_at = pdf_text.find(without_spaces(id + name), pdf_at);
        ASSERT_NE(pdf_at, std::string::npos) << id << "\n" << pdf_text;
        int number = 0;
        for (const auto& item : variant.at("items")) {
            const std::string item_id = item.at("id");
            const std::string answer = item.at("answer").at("text");
            const std::string line = "| " + std::to_string(++number) + " | " + item_id + " | " +
                                     std::to_string(item.at("points").get<int>()) + " | " +
                                     qtutor::markdown_math(item.at("answer").at("latex").get<std::string>()) + " |\n";
            md_at = md.find(line, md_at);
            EXPECT_NE(md_at, std::string::npos) << line;
            pdf_at = pdf_text.find(std::to_string(number) + item_id + std::to_string(item.at("points").get<int>()), pdf_at);
            EXPECT_NE(pdf_at, std::string::npos) << item_id;
            // Typeset math reads back in one piece only where it is a plain number: the norm's.
            if (item.at("kind") == "norm") {
                const std::string value = without_spaces(answer.substr(answer.find("= ") + 2));
                EXPECT_NE(pdf_text.find(value, pdf_at), std::string::npos) << value;
            }
        }
    }

    // One student, one page, as an exam: padded to two, the instructions instead of the rules.
    const fs::path one = fresh_folder("class-pdfs-one");
    const fs::path single = write_roster("class-pdfs-one", "id,name\nx1,Ada Lovelace\n");
    const auto r1 = sheet({"--out", one.string(), "--students", single.string(), "--sections", "norm", "--count", "1",
                           "--formats", "pdf", "--exam"});
    ASSERT_EQ(r1.status, 0) << r1.err;
    EXPECT_EQ(page_count(one / "x1/worksheet.pdf"), 1);
    EXPECT_EQ(page_count(one / "worksheets.pdf"), 2);
    EXPECT_EQ(page_count(one / "answer-keys.pdf"), 2 * ((page_count(one / "x1/answer-key.pdf") + 1) / 2));
    const std::vector<std::string> exam_pages = page_texts(one / "worksheets.pdf");
    ASSERT_EQ(exam_pages.size(), 2U);
    EXPECT_NE(exam_pages[0].find("Exam: work alone"), std::string::npos) << exam_pages[0];
    EXPECT_EQ(exam_pages[0].find("are different quantities"), std::string::npos) << exam_pages[0];
    EXPECT_TRUE(fs::exists(one / "class-key.pdf"));
}

TEST(SheetCommand, MalformedRostersNameTheLineAndWriteNothing) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"id,nom\ns1,Ana\n", "name"},
        {"id,name\ns1,Ana\n,Wei\n", ":3: empty student id"},
        {"id,name\ns1,Ana\ns2,Wei\ns1,Zoë\n", ":4: duplicate student id 's1' (first on line 2)"},
        {"id,name\n", "no students"},
    };
    int n = 0;
    for (const auto& [text, message] : cases) {
        const fs::path out = fresh_folder("bad-roster");
        const fs::path roster = write_roster("bad" + std::to_string(n++), text);
        const auto r = sheet({"--out", out.string(), "--students", roster.string()});
        EXPECT_EQ(r.status, 2) << text;
        EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
        EXPECT_TRUE(r.err.starts_with("qtutor: error: ")) << r.err;
        EXPECT_FALSE(fs::exists(out) && !fs::is_empty(out)) << "files were written for a bad roster";
    }
}

TEST(SheetCommand, ExistingFilesAreKeptUnlessForced) {
    const fs::path out = fresh_folder("keep");
    fs::create_directories(out);
    std::ofstream(out / "worksheet.md") << "the teacher's own notes";
    const auto kept = sheet({"--out", out.string()});
    EXPECT_EQ(kept.status, 2);
    EXPECT_NE(kept.err.find("exists already (use --force to overwrite)"), std::string::npos) << kept.err;
    EXPECT_EQ(read_file(out / "worksheet.md"), "the teacher's own notes");
    EXPECT_FALSE(fs::exists(out / "answer-key.md")) << "nothing is half-written";
    const auto forced = sheet({"--out", out.string(), "--force"});
    EXPECT_EQ(forced.status, 0) << forced.err;
    EXPECT_NE(read_file(out / "worksheet.md"), "the teacher's own notes");
}

TEST(SheetCommand, PdfWithoutTexIsAClearMessage) {
    const fs::path out = fresh_folder("no-tex");
    // A PATH with no pdflatex on it.
    const auto r = sheet({"--out", out.string(), "--formats", "md,pdf"}, {"PATH=/nonexistent"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("pdflatex"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / "worksheet.md"));
}

TEST(SheetCommand, BadOptionsAreOneLine) {
    const fs::path out = fresh_folder("bad-options");
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"--sections", "norm,frobnicate"}, {"--formats", "md,docx"}, {"--difficulty", "brutal"},
             {"--count", "0"}, {"--templates", "/nonexistent-templates"}, {"--students", "/nonexistent.csv"}}) {
        std::vector<std::string> with_out = args;
        with_out.insert(with_out.end(), {"--out", out.string()});
        const auto r = sheet(with_out);
        EXPECT_EQ(r.status, 2) << args[0];
        EXPECT_TRUE(r.err.starts_with("qtutor: error: ")) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
}

// --points sets the worth of exercises by kind or section over the kinds' own;
// the worksheet, its total, the key and the Moodle bank say the same.
TEST(SheetCommand, PointsByKindAndSectionReachEveryFormat) {
    const fs::path out = fresh_folder("points");
    ASSERT_EQ(sheet({"--out", out.string(), "--formats", "md,json,moodle", "--seed", "4", "--sections",
                     "norm,product,rotate", "--count", "1", "--points", "3,product=12,rotate=6"})
                  .status,
              0);
    const std::string md = read_file(out / "worksheet.md");
    EXPECT_NE(md.find("**Exercise 1** (3 points). "), std::string::npos) << md;  // norm: the number for every exercise
    EXPECT_NE(md.find("**Exercise 2** (12 points). "), std::string::npos) << md; // product
    EXPECT_NE(md.find("**Exercise 3** (6 points). "), std::string::npos) << md;  // rotate
    EXPECT_NE(md.find(" / 21\n"), std::string::npos) << md;
    const json key = json::parse(read_file(out / "answer-key.json"));
    std::vector<int> points;
    for (const json& item : key.at("variants")[0].at("items")) points.push_back(item.at("points").get<int>());
    EXPECT_EQ(points, (std::vector<int>{3, 12, 6}));
    const std::string moodle = read_file(out / "moodle.xml");
    EXPECT_NE(moodle.find("<defaultgrade>3</defaultgrade>"), std::string::npos);
    EXPECT_NE(moodle.find("{3:NUMERICAL:"), std::string::npos);  // product: 12 over 4 boxes
    EXPECT_NE(moodle.find("{2:NUMERICAL:"), std::string::npos);  // rotate: 6 over 3 boxes

    // Without --points, each kind's own: a norm 2, a product 8, a rotated vector 9.
    const fs::path plain = fresh_folder("points-default");
    ASSERT_EQ(sheet({"--out", plain.string(), "--formats", "md", "--seed", "4", "--sections", "norm,product,rotate",
                     "--count", "1"})
                  .status,
              0);
    EXPECT_NE(read_file(plain / "worksheet.md").find(" / 19\n"), std::string::npos);
}

TEST(SheetCommand, PointsTheMoodleBankCannotSplitAreOneLineAndNothingIsWritten) {
    const fs::path out = fresh_folder("points-bad");
    for (const auto& [points, formats, message] : std::vector<std::tuple<std::string, std::string, std::string>>{
             {"product=6", "md,moodle",
              "qtutor: error: --points: a product exercise worth 6 does not split into whole points over the 4 answer "
              "boxes of its Moodle question; give it a multiple of 4\n"},
             {"nrom=2", "md", "qtutor: error: --points: unknown section 'nrom'; valid: "},
             {"product=0", "md", "qtutor: error: --points: 0 in 'product=0' is outside 1 to 100\n"}}) {
        const auto r = sheet({"--out", out.string(), "--formats", formats, "--sections", "norm,product", "--points", points});
        EXPECT_EQ(r.status, 2) << points;
        EXPECT_EQ(r.err.substr(0, message.size()), message) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(out)) << points;
    }
    // Without the Moodle bank, any whole number will do.
    EXPECT_EQ(sheet({"--out", out.string(), "--formats", "md", "--sections", "norm,product", "--points", "product=6"}).status, 0);
}

namespace {

// Runs of white space as one space: the text as a reader sees it, wherever a renderer breaks lines.
std::string collapse_space(const std::string& text) {
    std::string out;
    for (const char c : text) {
        const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
        if (space && (out.empty() || out.back() == ' ')) continue;
        out += space ? ' ' : c;
    }
    return out;
}

} // namespace

// Issue 15: every worksheet states how answers are judged, in the checker's own numbers,
// exams too; the keys (which state the rule per item in JSON) do not repeat it.
TEST(SheetCommand, EveryWorksheetSaysHowToAnswer) {
    const std::string policy = qtutor::answering_policy(qtutor::CheckPolicy{});
    for (const qtutor::KindInfo& info : qtutor::all_kinds()) {
        // One line serves every exercise: each kind's default has the same numbers.
        EXPECT_EQ(qtutor::answering_policy(qtutor::default_check_policy(info.kind)), policy) << info.name;
    }
    EXPECT_NE(policy.find("3 significant figures"), std::string::npos) << policy;
    EXPECT_NE(policy.find("within 0.1 of a degree"), std::string::npos) << policy;
    const bool pdf = have_program("pdflatex") && have_program("pdftotext");
    for (const bool exam : {false, true}) {
        const fs::path out = fresh_folder(exam ? "policy-exam" : "policy");
        std::vector<std::string> args{"--sections", "product,angle,rotate", "--count", "1", "--seed", "4", "--out",
                                      out.string(), "--formats", pdf ? "md,tex,html,pdf" : "md,tex,html"};
        if (exam) args.push_back("--exam");
        const auto r = sheet(args);
        ASSERT_EQ(r.status, 0) << r.err;
        // The LaTeX source escapes the text (",{}"): its PDF is read back below.
        for (const char* file : {"worksheet.md", "worksheet.html"}) {
            EXPECT_NE(collapse_space(read_file(out / file)).find(policy), std::string::npos) << file;
        }
        for (const char* file : {"answer-key.md", "answer-key.tex", "answer-key.html"}) {
            EXPECT_EQ(collapse_space(read_file(out / file)).find(policy), std::string::npos) << file;
        }
        if (pdf) {
            const auto text = run_process("/usr/bin/pdftotext", {(out / "worksheet.pdf").string(), "-"});
            EXPECT_NE(collapse_space(text.out).find(policy), std::string::npos) << text.out.substr(0, 600);
        }
    }
}

// Issue 19: a run killed while pdflatex worked (SIGKILL) leaves its private folder in the
// temporary folder; the next PDF run removes it, in one line, and leaves alone the folders
// of runs still alive and anything not named like ours.
TEST(SheetCommand, APdfFolderAKilledRunLeftIsRemovedByTheNextRun) {
    QTUTOR_REQUIRE_TOOL(have_program("pdflatex"), "pdflatex");
    const fs::path tmp = qtutor::testing::scratch_folder("sheet-stale-pdf") / "tmp";
    fs::create_directories(tmp);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) ::_exit(0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child); // now no process has this id
    const fs::path stale = tmp / ("qtutor-pdf-" + std::to_string(child) + "-AbCdEf");
    const fs::path alive = tmp / ("qtutor-pdf-" + std::to_string(::getpid()) + "-GhIjKl");
    const fs::path other = tmp / "qtutor-pdf-notes";
    for (const fs::path& folder : {stale, alive, other}) fs::create_directories(folder);
    std::ofstream(stale / "texput.log") << "what the killed run wrote\n";
    const fs::path out = fresh_folder("stale-pdf-out");
    const auto r = sheet({"--sections", "norm", "--count", "1", "--formats", "pdf", "--out", out.string()},
                         {"PATH=" + std::string(std::getenv("PATH")), "TMPDIR=" + tmp.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_EQ(r.err, "qtutor: note: removed " + stale.string() + ", which a killed run of pdflatex left\n");
    EXPECT_TRUE(fs::exists(alive));
    EXPECT_TRUE(fs::exists(other));
    EXPECT_TRUE(fs::exists(out / "worksheet.pdf"));
    // The run's own folders are gone too: only the two that are not stale are left.
    std::set<std::string> left;
    for (const auto& e : fs::directory_iterator(tmp)) left.insert(e.path().filename().string());
    EXPECT_EQ(left, (std::set<std::string>{alive.filename().string(), other.filename().string()}));
    // No temporary folder at all: one line, exit status 2, nothing written.
    const fs::path none = fresh_folder("no-tmp-out");
    const auto missing = sheet({"--sections", "norm", "--count", "1", "--formats", "pdf", "--out", none.string()},
                               {"PATH=" + std::string(std::getenv("PATH")), "TMPDIR=" + (tmp / "missing").string()});
    EXPECT_EQ(missing.status, 2);
    EXPECT_TRUE(missing.err.starts_with("qtutor: error: no temporary folder for pdflatex (TMPDIR): ")) << missing.err;
    EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
    EXPECT_FALSE(fs::exists(none));
}

// Issue 19: the header's texts are printed on every sheet; bytes that are not UTF-8 are
// refused in one line, with nothing written, not printed as U+FFFD.
TEST(SheetCommand, AHeaderThatIsNotUtf8IsOneLineAndNothingIsWritten) {
    for (const char* option : {"--title", "--school", "--course", "--date"}) {
        const fs::path out = fresh_folder(std::string("not-utf8") + option);
        const auto r = sheet({"--sections", "norm", "--count", "1", "--formats", "md", "--out", out.string(), option,
                              "Caf\xE9 \xFF"});
        EXPECT_EQ(r.status, 2) << option;
        EXPECT_EQ(r.err, std::string("qtutor: error: ") + option + " is not valid UTF-8: write it in UTF-8\n");
        EXPECT_FALSE(fs::exists(out)) << option;
    }
    const fs::path out = fresh_folder("utf8-title");
    ASSERT_EQ(sheet({"--sections", "norm", "--count", "1", "--formats", "md", "--out", out.string(), "--title", "Café ☕ 李娜"}).status, 0);
    EXPECT_NE(read_file(out / "worksheet.md").find("# Café ☕ 李娜\n"), std::string::npos);
}

// Issue 17: no section heading at the foot of a page without its first exercise: on
// every page of worksheets of every section and level, each heading is followed on that
// page by an exercise (pdftotext's page text; titles as content/sections.json has them).
TEST(SheetCommand, EveryHeadingIsOnThePageOfItsFirstExercise) {
    QTUTOR_REQUIRE_TOOL(have_program("pdflatex") && have_program("pdftotext"), "pdflatex and pdftotext");
    const auto& sections = qtutor::generator_spec().sections;
    // Every section by name: `all` leaves out the optional ones (units, compose).
    std::string every;
    for (const auto& section : sections) every += (every.empty() ? "" : ",") + section.slug;
    int headings = 0;
    for (const char* level : {"easy", "medium", "hard"}) {
        for (const char* count : {"1", "2", "3"}) {
            const fs::path out = fresh_folder(std::string("headings-") + level + count);
            const auto r = sheet({"--sections", every, "--count", count, "--difficulty", level, "--seed", "3",
                                  "--formats", "pdf", "--out", out.string()});
            ASSERT_EQ(r.status, 0) << r.err;
            for (const char* document : {"worksheet.pdf", "answer-key.pdf"}) {
            const std::vector<std::string> pages = page_texts(out / document);
            for (std::size_t page = 0; page < pages.size(); ++page) {
                for (const auto& section : sections) {
                    const std::size_t at = pages[page].find(section.chapter + " " + section.title + "\n");
                    if (at == std::string::npos) continue;
                    ++headings;
                    EXPECT_NE(pages[page].find("Exercise", at), std::string::npos)
                        << document << ", " << level << " count " << count << ": " << section.chapter
                        << " at the foot of page " << page + 1;
                }
            }
            }
        }
    }
    EXPECT_EQ(headings, 2 * 9 * static_cast<int>(sections.size()));
}
