#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/latex_compile.hpp"
#include "support/required_tool.hpp"
#include "support/run_process.hpp"

// `qtutor sheet --formats html` as a reader gets it: the real binary writes the
// pages, Debian's chromium loads them from disk (headless, offline, a fresh
// profile) and runs their inline KaTeX; the tests read the DOM it leaves.
namespace {

namespace fs = std::filesystem;
using qtutor::testing::run_process;

// A title that would run as a script if the page did not escape it.
const std::string hostile_title = "<script>alert(1)</script> & \"Tom's\" homework";

std::string read_all(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t count = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++count;
    return count;
}

std::optional<fs::path> chromium() { return qtutor::testing::find_on_path("chromium"); }

// Chromium headless on `page` with `extra` arguments: no sandbox (CI runs as
// root), no GPU, no network of its own, a profile of its own. `timeout` ends a
// browser that hangs, so that the test fails instead of blocking the suite.
qtutor::testing::ProcessResult run_chromium(const fs::path& page, const std::vector<std::string>& extra,
                                            const std::string& stem) {
    const fs::path profile = qtutor::testing::scratch_folder("chromium-" + stem);
    std::vector<std::string> arguments{"120",
                                       chromium()->string(),
                                       "--headless",
                                       "--no-sandbox",
                                       "--disable-gpu",
                                       "--disable-quic",
                                       "--no-first-run",
                                       "--disable-background-networking",
                                       "--disable-component-update",
                                       "--disable-sync",
                                       "--user-data-dir=" + profile.string()};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    arguments.push_back("file://" + fs::absolute(page).string());
    const auto timeout = qtutor::testing::find_on_path("timeout");
    if (!timeout) throw std::runtime_error("timeout (coreutils) is not on PATH");
    return run_process(timeout->string(), arguments);
}

// The text without every piece from an `open` string to the next `close`
// string (both included). A std::regex would overflow the stack on 600 kB of
// inline KaTeX.
std::string without(const std::string& text, const std::string& open, const std::string& close) {
    std::string out;
    std::size_t pos = 0;
    for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, pos)) {
        const std::size_t end = text.find(close, at + open.size());
        if (end == std::string::npos) break;
        out.append(text, pos, at - pos);
        pos = end + close.size();
    }
    return out + text.substr(pos);
}

// The markup without <script> and <style> elements (Chromium writes them
// without attributes, as the page has them).
std::string without_code(const std::string& html) {
    return without(without(html, "<script>", "</script>"), "<style>", "</style>");
}

// What a reader sees of a DOM: its text without scripts, style sheets and
// KaTeX's MathML copy (hidden; its <annotation> holds the TeX source), tags
// removed and the entities Chromium writes decoded.
std::string visible_text(const std::string& dom) {
    std::string text = without(without(without_code(dom), "<span class=\"katex-mathml\">", "</math></span>"), "<", ">");
    for (const auto& [entity, character] : std::vector<std::pair<std::string, std::string>>{
             {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&nbsp;", " "}, {"&amp;", "&"}}) {
        std::string out;
        std::size_t pos = 0;
        for (std::size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, pos)) {
            out.append(text, pos, at - pos);
            out += character;
            pos = at + entity.size();
        }
        text = out + text.substr(pos);
    }
    return text;
}

// A sheet of every section, one exercise each, written by the real binary.
fs::path write_sheet(const std::string& stem) {
    const fs::path out = qtutor::testing::scratch_folder(stem) / "sheet";
    const auto result = run_process(QTUTOR_BINARY, {"sheet", "--sections", "all", "--count", "1", "--seed", "2024",
                                                    "--difficulty", "medium", "--title", hostile_title, "--school",
                                                    "Springfield High", "--formats", "html", "--out", out.string(), "-q"});
    EXPECT_EQ(result.status, 0) << result.err;
    return out;
}

struct Rendered {
    std::string page; // as written
    std::string dom;  // after Chromium ran its scripts
};

Rendered load(const fs::path& page, const std::string& stem) {
    const auto result = run_chromium(page, {"--dump-dom"}, stem);
    EXPECT_EQ(result.status, 0) << result.err;
    return {read_all(page), result.out};
}

// KaTeX's script and the page's own; a worksheet also carries the WebAssembly
// module for its answer boxes' "Read as" when the program was built with it.
constexpr std::size_t key_scripts = 2;
constexpr std::size_t worksheet_scripts = QTUTOR_WEB_MODULE_BUILT ? 3 : 2;

void expect_math_rendered(const Rendered& rendered, std::size_t scripts) {
    const std::size_t formulas = count_of(without_code(rendered.page), "<span class=\"math\">");
    ASSERT_GT(formulas, 10u);
    ASSERT_TRUE(rendered.dom.find("</html>") != std::string::npos) << rendered.dom.substr(0, 500);
    // One KaTeX rendering per formula, none of them an error.
    // (KaTeX's script itself names the class katex-error.)
    const std::string markup = without_code(rendered.dom);
    EXPECT_EQ(count_of(markup, "<span class=\"katex\">"), formulas);
    EXPECT_EQ(count_of(markup, "<span class=\"katex-html\" aria-hidden=\"true\">"), formulas);
    EXPECT_EQ(markup.find("katex-error"), std::string::npos);
    const std::string text = visible_text(rendered.dom);
    EXPECT_EQ(text.find('$'), std::string::npos) << text;
    EXPECT_EQ(text.find("\\frac"), std::string::npos) << text;
    EXPECT_EQ(text.find('\\'), std::string::npos) << text; // no TeX command left unrendered
    // The title is text: the page holds its scripts, nothing more.
    EXPECT_NE(text.find(hostile_title), std::string::npos);
    EXPECT_EQ(count_of(rendered.dom, "<script"), scripts);
}

} // namespace

TEST(HtmlInChromium, AnswerKeyMathIsRenderedByKatexAndKeptAsAScreenshot) {
    QTUTOR_REQUIRE_TOOL(chromium(), "chromium");
    const fs::path sheet = write_sheet("html-key");
    const Rendered key = load(sheet / "answer-key.html", "key-dom");
    expect_math_rendered(key, key_scripts);
    // Every exercise's steps are there, open, and fold.
    EXPECT_EQ(count_of(key.dom, "<article class=\"exercise\""), count_of(key.page, "<article class=\"exercise\""));
    EXPECT_GT(count_of(key.dom, "<details class=\"steps\" open=\"\">"), 10u);

    const fs::path artifacts = QTUTOR_ARTIFACT_DIR;
    fs::create_directories(artifacts);
    const fs::path png = artifacts / "answer-key.png";
    fs::remove(png);
    const auto shot = run_chromium(sheet / "answer-key.html", {"--screenshot=" + png.string(), "--window-size=1200,3000",
                                                               "--hide-scrollbars"},
                                   "key-png");
    ASSERT_EQ(shot.status, 0) << shot.err;
    const std::string bytes = read_all(png);
    ASSERT_GT(bytes.size(), 20000u) << png; // a page of text and math, not a blank
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

// The texts of the step phrases of a page (<span class="phrase">…</span>) that
// hold no entity, whitespace made single spaces.
std::vector<std::string> step_phrases(const std::string& page) {
    std::vector<std::string> out;
    const std::string open = "<span class=\"phrase\">";
    for (std::size_t at = page.find(open); at != std::string::npos; at = page.find(open, at + 1)) {
        const std::size_t start = at + open.size();
        const std::string phrase = page.substr(start, page.find("</span>", start) - start);
        if (phrase.find('&') == std::string::npos) out.push_back(phrase);
    }
    return out;
}

std::string single_spaced(const std::string& text) {
    std::string out;
    for (const char c : text) {
        const bool space = c == ' ' || c == '\n' || c == '\t' || c == '\f' || c == '\r';
        if (space && (out.empty() || out.back() == ' ')) continue;
        out += space ? ' ' : c;
    }
    return out;
}

TEST(HtmlInChromium, PrintingOpensFoldedSteps) {
    QTUTOR_REQUIRE_TOOL(chromium(), "chromium");
    const auto pdftotext = qtutor::testing::find_on_path("pdftotext");
    QTUTOR_REQUIRE_TOOL(pdftotext, "pdftotext");
    const fs::path sheet = write_sheet("html-print");
    // A reader folds every step, then prints.
    std::string page = read_all(sheet / "answer-key.html");
    const std::string open = "<details class=\"steps\" open>";
    std::size_t folded = 0;
    for (std::size_t at = page.find(open); at != std::string::npos; at = page.find(open, at)) {
        page.replace(at, open.size(), "<details class=\"steps\">");
        ++folded;
    }
    ASSERT_GT(folded, 10u);
    const fs::path folded_page = sheet / "folded.html";
    std::ofstream(folded_page, std::ios::binary) << page;
    const fs::path pdf = sheet / "folded.pdf";
    const auto print = run_chromium(folded_page, {"--print-to-pdf=" + pdf.string(), "--no-pdf-header-footer"}, "print");
    ASSERT_EQ(print.status, 0) << print.err;
    const auto text = run_process(pdftotext->string(), {pdf.string(), "-"});
    ASSERT_EQ(text.status, 0) << text.err;
    const std::string printed = single_spaced(text.out);
    const std::vector<std::string> phrases = step_phrases(page);
    ASSERT_GT(phrases.size(), 20u);
    for (const auto& phrase : phrases) EXPECT_NE(printed.find(single_spaced(phrase)), std::string::npos) << phrase;
    EXPECT_EQ(printed.find("Unfold all steps"), std::string::npos); // the toolbar is not printed
}

TEST(HtmlInChromium, WorksheetMathIsRenderedByKatex) {
    QTUTOR_REQUIRE_TOOL(chromium(), "chromium");
    const fs::path sheet = write_sheet("html-worksheet");
    const Rendered worksheet = load(sheet / "worksheet.html", "worksheet-dom");
    expect_math_rendered(worksheet, worksheet_scripts);
    EXPECT_EQ(worksheet.dom.find("class=\"steps\""), std::string::npos);
}

TEST(HtmlSheet, EachStudentGetsPagesWithTheirNameEscapedAndNothingIsOverwritten) {
    const fs::path folder = qtutor::testing::scratch_folder("html-roster");
    std::ofstream(folder / "roster.csv", std::ios::binary) << "id,name\ns01,\"<b>Ana</b> & \"\"Tom's\"\"\"\ns02,Bo\n";
    const fs::path out = folder / "out";
    const std::vector<std::string> arguments{"sheet",   "--students", (folder / "roster.csv").string(), "--sections", "norm",
                                             "--count", "1",          "--formats", "html",  "--out", out.string(), "-q"};
    const auto first = run_process(QTUTOR_BINARY, arguments);
    ASSERT_EQ(first.status, 0) << first.err;
    for (const char* student : {"s01", "s02"}) {
        for (const char* page : {"worksheet.html", "answer-key.html"}) {
            EXPECT_TRUE(read_all(out / student / page).starts_with("<!DOCTYPE html>")) << student << "/" << page;
        }
    }
    const std::string key = read_all(out / "s01/answer-key.html");
    EXPECT_NE(key.find("Student: &lt;b&gt;Ana&lt;/b&gt; &amp; &quot;Tom&#39;s&quot; (s01)"), std::string::npos);
    EXPECT_EQ(key.find("<b>Ana"), std::string::npos);
    // A second run refuses to overwrite and leaves the pages as they were.
    const auto again = run_process(QTUTOR_BINARY, arguments);
    EXPECT_EQ(again.status, 2);
    EXPECT_TRUE(again.err.starts_with("qtutor: error: ")) << again.err;
    EXPECT_EQ(read_all(out / "s01/answer-key.html"), key);
    const auto unknown = run_process(QTUTOR_BINARY, {"sheet", "--formats", "htm", "--out", (folder / "x").string()});
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.err.find("unknown format 'htm'"), std::string::npos) << unknown.err;
    EXPECT_FALSE(fs::exists(folder / "x"));
}

TEST(HtmlInChromium, APrintedWorksheetKeepsItsAnswerBoxesAndLeavesOutTheHandIn) {
    QTUTOR_REQUIRE_TOOL(chromium(), "chromium");
    const auto pdftotext = qtutor::testing::find_on_path("pdftotext");
    QTUTOR_REQUIRE_TOOL(pdftotext, "pdftotext");
    const fs::path sheet = write_sheet("html-print-worksheet");
    const std::string page = read_all(sheet / "worksheet.html");
    const std::size_t exercises = count_of(page, "<article class=\"exercise\"");
    ASSERT_GT(exercises, 10u);
    ASSERT_EQ(count_of(page, "name=\"answer\""), exercises);
    const fs::path pdf = sheet / "worksheet.pdf";
    const auto print = run_chromium(sheet / "worksheet.html", {"--print-to-pdf=" + pdf.string(), "--no-pdf-header-footer"},
                                    "print-worksheet");
    ASSERT_EQ(print.status, 0) << print.err;
    const auto text = run_process(pdftotext->string(), {pdf.string(), "-"});
    ASSERT_EQ(text.status, 0) << text.err;
    const std::string printed = single_spaced(text.out);
    // Every exercise with its answer box's label, in order; the browser's part left out.
    std::size_t at = 0;
    for (std::size_t i = 1; i <= exercises; ++i) {
        at = printed.find("Exercise " + std::to_string(i) + " ", at);
        ASSERT_NE(at, std::string::npos) << "exercise " << i << " is not printed";
        const std::size_t next = printed.find("Exercise " + std::to_string(i + 1) + " ", at);
        EXPECT_NE(printed.substr(at, next - at).find("Answer"), std::string::npos) << "exercise " << i << " has no answer box";
    }
    for (const char* left_out : {"Download my answers", "Hand in", "Your answers stay in this browser"}) {
        EXPECT_EQ(printed.find(left_out), std::string::npos) << left_out;
    }
}
