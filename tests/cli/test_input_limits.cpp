// Issue 19's inputs checked at the door: the same limits for sheet, check and
// grade, rosters and answers that are UTF-8 (or said to be Latin-1), seeds in
// range, spreadsheet formulas neutralised, terminal escapes shown harmless, and
// pdflatex under a time limit. The real binary, in a child process.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/answer_key_fixture.hpp"
#include "support/required_tool.hpp"
#include "support/run_process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace qtutor::testing;

namespace {

ProcessResult qtutor_run(const std::string& command, std::vector<std::string> args) {
    args.insert(args.begin(), command);
    if (command == "sheet") args.push_back("--quiet");
    return run_process(QTUTOR_BINARY, args);
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

bool one_error_line(const ProcessResult& r) { return r.err.starts_with("qtutor: error: ") && lines(r.err) == 1; }

std::vector<std::string> small_sheet(const fs::path& out) {
    return {"--out", out.string(), "--sections", "product", "--count", "1", "--formats", "json"};
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

} // namespace

// F7: what sheet writes, check and grade read back; what they would refuse, sheet refuses first.
TEST(InputLimits, SheetRefusesWhatTheKeyReaderWouldRefuse) {
    const fs::path folder = fresh_folder("limits-sheet");
    const std::string long_name(1001, 'n');
    const std::string long_id(201, 'i');
    struct Case {
        std::string roster;
        std::vector<std::string> options;
        std::string message;
    };
    const std::vector<Case> cases{
        {"id,name\ns1,Ana\ns2," + long_name + "\n", {}, "roster.csv:3: the name is longer than 1000 bytes"},
        {"id,name\n" + long_id + ",Ana\n", {}, "roster.csv:2: the id is longer than 200 bytes"},
        {"", {"--title", long_name}, "--title is longer than 1000 bytes"},
        {"", {"--school", long_name}, "--school is longer than 1000 bytes"},
        {"", {"--course", long_name}, "--course is longer than 1000 bytes"},
        {"", {"--date", long_name}, "--date is longer than 1000 bytes"},
    };
    int n = 0;
    for (const auto& c : cases) {
        const fs::path out = folder / ("out" + std::to_string(n++));
        std::vector<std::string> args = with(small_sheet(out), c.options);
        if (!c.roster.empty()) args = with(args, {"--students", write_text(folder / "roster.csv", c.roster).string()});
        const auto r = qtutor_run("sheet", args);
        EXPECT_EQ(r.status, 2) << c.message;
        EXPECT_TRUE(one_error_line(r)) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out / "answer-key.json"));
    }
    // At the limits a sheet is written, and its key reads back.
    const fs::path out = folder / "at-limit";
    const fs::path roster = write_text(folder / "roster.csv", "id,name\n" + std::string(200, 'i') + "," +
                                                                  std::string(1000, 'n') + "\n");
    ASSERT_EQ(qtutor_run("sheet", with(small_sheet(out), {"--students", roster.string(), "--title",
                                                          std::string(1000, 't')}))
                  .status,
              0);
    const auto r = qtutor_run("check", {"--key", (out / "answer-key.json").string(), "--student",
                                        std::string(200, 'i'), "--item", "product-1", "--answer", "[1,2,3,4]"});
    EXPECT_EQ(r.status, 1) << r.err;
}

// F8: a Latin-1 roster is refused unless said to be Latin-1; then names are right.
TEST(InputLimits, RostersAndAnswersMustBeUtf8OrSaidToBeLatin1) {
    const fs::path folder = fresh_folder("limits-utf8");
    const fs::path roster = write_text(folder / "roster.csv", "id,name\ns1,Ana\ns2,Jos\xE9\n");
    const auto refused = qtutor_run("sheet", with(small_sheet(folder / "refused"), {"--students", roster.string()}));
    EXPECT_EQ(refused.status, 2);
    EXPECT_TRUE(one_error_line(refused)) << refused.err;
    EXPECT_NE(refused.err.find("roster.csv:3: the name is not valid UTF-8 (byte 4 is 0xE9)"), std::string::npos)
        << refused.err;
    EXPECT_NE(refused.err.find("--encoding latin1"), std::string::npos) << refused.err;
    EXPECT_FALSE(fs::exists(folder / "refused" / "answer-key.json"));

    const fs::path out = folder / "latin1";
    const auto read = qtutor_run("sheet", with(small_sheet(out), {"--students", roster.string(), "--encoding", "latin1"}));
    ASSERT_EQ(read.status, 0) << read.err;
    const json key = json::parse(read_text(out / "answer-key.json"));
    EXPECT_EQ(key["variants"][1]["student"]["name"], "Jos\u00E9");

    // Two ids that differ only in bytes that are not UTF-8 no longer merge into one.
    const fs::path ids = write_text(folder / "ids.csv", "id,name\n\xE9,A\n\xE8,B\n");
    EXPECT_EQ(qtutor_run("sheet", with(small_sheet(folder / "ids"), {"--students", ids.string()})).status, 2);

    // grade: an answers file that is not UTF-8 names the file and line.
    const fs::path hand = write_text(folder / "key.json", hand_written_key());
    const fs::path answers = write_text(folder / "answers.csv", "student_id,item,answer\nAna,product-1,1\nJos\xE9,product-1,2\n");
    const auto graded = qtutor_run("grade", {"--key", hand.string(), "--answers", answers.string()});
    EXPECT_EQ(graded.status, 2);
    EXPECT_TRUE(one_error_line(graded)) << graded.err;
    EXPECT_NE(graded.err.find("answers.csv:3: the student_id is not valid UTF-8"), std::string::npos) << graded.err;
    const auto latin1 = qtutor_run("grade", {"--key", hand.string(), "--answers", answers.string(), "--encoding", "latin1"});
    EXPECT_EQ(latin1.status, 0) << latin1.err;
    EXPECT_NE(latin1.out.find("Jos\u00E9,"), std::string::npos) << latin1.out;
}

// F11: seeds outside 0 ... 2^64 - 1 are refused, not saturated or wrapped.
TEST(InputLimits, SeedsOutOfRangeAreRefused) {
    const fs::path folder = fresh_folder("limits-seed");
    for (const std::string seed : {"20261217123456789012", "20261217123456789013", "18446744073709551616", "-1", "1e3", ""}) {
        const auto r = qtutor_run("sheet", with(small_sheet(folder / "out"), {"--seed", seed}));
        EXPECT_EQ(r.status, 2) << seed;
        EXPECT_TRUE(one_error_line(r)) << r.err;
        EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(folder / "out" / "answer-key.json")) << seed;
        const auto p = run_process(QTUTOR_BINARY, {"practice", "--seed", seed}, "quit\n");
        EXPECT_EQ(p.status, 2) << seed;
        EXPECT_TRUE(one_error_line(p)) << p.err;
    }
    const auto big = qtutor_run("sheet", with(small_sheet(folder / "max"), {"--seed", "18446744073709551615"}));
    EXPECT_EQ(big.status, 0) << big.err;
    EXPECT_EQ(json::parse(read_text(folder / "max" / "answer-key.json"))["seed"], "18446744073709551615");
}

// F6: cells a spreadsheet would run as formulas get a ' in front in grades.csv;
// negative numbers stay numbers.
TEST(InputLimits, FormulasInGradesCsvAreNeutralised) {
    const fs::path folder = fresh_folder("limits-formula");
    const fs::path key = write_text(folder / "key.json", hand_written_key());
    const fs::path answers = write_text(
        folder / "answers.csv",
        "student_id,item,answer\n\"=HYPERLINK(\"\"http://x\"\",\"\"y\"\")\",product-1,1\n+cmd,product-1,1\n"
        "@SUM(1),product-1,1\n-2+3,product-1,1\n-2,product-1,1\n\"'=1\",product-1,1\n");
    const auto r = qtutor_run("grade", {"--key", key.string(), "--answers", answers.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\n\"'=HYPERLINK(\"\"http://x\"\",\"\"y\"\")\","), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\n'+cmd,"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\n'@SUM(1),"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\n'-2+3,"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\n-2,"), std::string::npos) << r.out;
    // A ' before a formula is taken away on reading, as grades.csv puts it: '=1 is the id =1.
    EXPECT_EQ(r.out.find("''=1"), std::string::npos) << r.out;
    for (const char c : {'=', '+', '@'}) {
        EXPECT_EQ(r.out.find(std::string("\n") + c), std::string::npos) << r.out;
    }
}

// F14: one answer is at most 10,000 bytes: check refuses a longer one; grade grades it invalid.
TEST(InputLimits, AnAnswerLongerThanTheLimit) {
    const fs::path folder = fresh_folder("limits-answer");
    const fs::path key = write_text(folder / "key.json", hand_written_key());
    const std::string huge = "[4, 3, 4, 7" + std::string(10'000, ' ') + "]";
    const auto r = qtutor_run("check", {"--key", key.string(), "--item", "product-1", "--answer", huge});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "qtutor: error: --answer is longer than 10000 bytes\n");
    EXPECT_EQ(qtutor_run("check", {"--key", key.string(), "--item", "product-1", "--answer", huge.substr(0, 9999) + "]"})
                  .status,
              0);
    const fs::path answers = write_text(folder / "answers.csv",
                                        "student_id,item,answer\nAna,product-1,\"" + huge + "\"\nWei,product-1,\"[4,3,4,7]\"\n");
    const auto g = qtutor_run("grade", {"--key", key.string(), "--answers", answers.string()});
    EXPECT_EQ(g.status, 0) << g.err;
    EXPECT_NE(g.out.find("Ana,,product-1,product,invalid,0,0,,"), std::string::npos) << g.out.substr(0, 400);
    EXPECT_NE(g.out.find("longer than 10000 bytes"), std::string::npos);
    EXPECT_NE(g.out.find("Wei,,product-1,product,correct"), std::string::npos);
}

// F15: control characters are never echoed raw to the terminal.
TEST(InputLimits, ControlCharactersAreEscapedWhenEchoed) {
    const fs::path folder = fresh_folder("limits-escape");
    const fs::path key = write_text(folder / "key.json", hand_written_key());
    const std::string osc52 = "\x1b]52;c;aGVsbG8=\x07";
    const auto r = qtutor_run("check", {"--key", key.string(), "--item", "product-1", "--answer", osc52 + "[1,2,3,4]"});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\x07'), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\\x1b]52;c;aGVsbG8=\\x07[1,2,3,4]"), std::string::npos) << r.err;
    // An unknown item or student is quoted in the error message, escaped.
    const auto item = qtutor_run("check", {"--key", key.string(), "--item", "x\x1b[2J\xC2\x9B", "--answer", "1"});
    EXPECT_EQ(item.status, 2);
    EXPECT_NE(item.err.find("x\\x1b[2J\\u009b"), std::string::npos) << item.err;
    // grade's warnings quote ids.
    const fs::path answers = write_text(folder / "answers.csv", "student_id,item,answer\nAna,\"p\x1b]52;c;x\x07\",1\n");
    const auto g = qtutor_run("grade", {"--key", key.string(), "--answers", answers.string()});
    EXPECT_EQ(g.status, 1);
    EXPECT_EQ(g.err.find('\x1b'), std::string::npos) << g.err;
    EXPECT_NE(g.err.find("p\\x1b]52;c;x\\x07"), std::string::npos) << g.err;
    // practice echoes an answer it cannot read.
    const auto p = run_process(QTUTOR_BINARY, {"practice", "--seed", "1", "--sections", "product", "--count", "1"},
                               "\x1b]52;c;x\x07[1\nquit\n");
    EXPECT_EQ(p.out.find('\x1b'), std::string::npos) << p.out;
    EXPECT_NE(p.out.find("\\x1b]52;c;x\\x07[1"), std::string::npos) << p.out;
}

// F16: an error echoes at most a window of a long input, the caret still under the fault.
TEST(InputLimits, ALongInputIsCutAroundTheCaret) {
    const std::string operand = "[1, 2, 3, 4" + std::string(120'000, ' ') + "x]";
    const auto r = run_process(QTUTOR_BINARY, {"solve", "norm", operand});
    EXPECT_EQ(r.status, 2);
    ASSERT_EQ(lines(r.err), 3U) << r.err.substr(0, 300);
    EXPECT_LT(r.err.size(), 400U);
    const std::size_t first = r.err.find('\n') + 1;
    const std::string text = r.err.substr(first, r.err.find('\n', first) - first);
    const std::string caret = r.err.substr(r.err.find('\n', first) + 1);
    EXPECT_TRUE(text.starts_with("  …    ")) << text;
    // The caret stands under the x (columns, not bytes: … is one column, three bytes).
    const std::size_t x = text.find('x');
    ASSERT_NE(x, std::string::npos) << text;
    EXPECT_EQ(caret.find('^'), x - 2) << text << "\n" << caret;
}

// F16: a warning per bad row, but at most 20, then how many more.
TEST(InputLimits, GradeWarningsAreCapped) {
    const fs::path folder = fresh_folder("limits-warnings");
    const fs::path key = write_text(folder / "key.json", hand_written_key());
    std::string text = "student_id,item,answer\n";
    for (int i = 0; i < 1000; ++i) text += "Ana,product-1,\"[4,3,4,7]\"\n";
    const auto g = qtutor_run("grade", {"--key", key.string(), "--answers", write_text(folder / "a.csv", text).string()});
    EXPECT_EQ(g.status, 1);
    EXPECT_EQ(lines(g.err), 23U) << g.err; // 20 warnings, "and 979 more", the summary, the count
    EXPECT_NE(g.err.find("qtutor: warning: and 979 more row(s) of"), std::string::npos) << g.err;
    EXPECT_NE(g.err.find("999 of 1000 row(s)"), std::string::npos) << g.err;
}

// F10: a template that loops for ever is stopped at --pdf-timeout; its log is kept.
TEST(InputLimits, PdflatexIsStoppedAtItsTimeLimitAndItsLogKept) {
    QTUTOR_REQUIRE_TOOL(std::system("command -v pdflatex >/dev/null 2>&1") == 0, "pdflatex");
    const fs::path folder = fresh_folder("limits-pdf");
    fs::create_directories(folder / "templates/tex");
    write_text(folder / "templates/tex/worksheet.mustache", "\\documentclass{article}\\begin{document}\\def\\x{\\x}\\x\\end{document}\n");
    const fs::path out = folder / "out";
    // pdflatex's working folder is under this TMPDIR: its command line names it.
    const fs::path tmp = folder / "tmp";
    fs::create_directories(tmp);
    const std::vector<std::string> environment{std::string("PATH=") + std::getenv("PATH"), "TMPDIR=" + tmp.string()};
    const auto r = run_process(QTUTOR_BINARY, {"sheet", "--quiet", "--out", out.string(), "--sections", "product", "--count", "1",
                                               "--formats", "md,pdf", "--templates", (folder / "templates").string(),
                                               "--pdf-timeout", "2"},
                               {}, environment);
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(one_error_line(r)) << r.err;
    EXPECT_NE(r.err.find("pdflatex failed on worksheet.pdf: stopped after 2 s"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(log kept in " + (out / "worksheet.log").string() + ")"), std::string::npos) << r.err;
    // The log and nothing else.
    std::vector<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(out)) files.push_back(fs::relative(e.path(), out).string());
    EXPECT_EQ(files, std::vector<std::string>{"worksheet.log"});
    EXPECT_TRUE(fs::is_regular_file(out / "worksheet.log"));
    // No pdflatex of ours is left running, and its working folder is gone.
    // ([o] keeps the pattern from matching the shell that runs pgrep.)
    EXPECT_NE(std::system(("pgrep -f '[o]utput-directory=" + tmp.string() + "' >/dev/null").c_str()), 0);
    EXPECT_TRUE(fs::is_empty(tmp));

    // An error line of the log is quoted.
    write_text(folder / "templates/tex/worksheet.mustache", "\\documentclass{article}\\begin{document}\\nosuchcommand\\end{document}\n");
    const auto e = qtutor_run("sheet", {"--out", out.string(), "--force", "--sections", "product", "--count", "1", "--formats",
                                        "md,pdf", "--templates", (folder / "templates").string()});
    EXPECT_EQ(e.status, 2);
    EXPECT_TRUE(one_error_line(e)) << e.err;
    EXPECT_NE(e.err.find("pdflatex failed on worksheet.pdf: Undefined control sequence."), std::string::npos) << e.err;
    EXPECT_NE(read_text(out / "worksheet.log").find("nosuchcommand"), std::string::npos);
}
