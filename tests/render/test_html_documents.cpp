#include <filesystem>
#include <fstream>
#include <functional>
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qtutor/render/print/answer_display.hpp"
#include "qtutor/render/solution/html_renderer.hpp"
#include "qtutor/render/text/html_text.hpp"
#include "qtutor/render/sheet/katex_assets.hpp"
#include "qtutor/render/solution/prompt_renderer.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"
#include "qtutor/render/sheet/template_set.hpp"
#include "render/sheet_fixtures.hpp"
#include "render/solution_fixtures.hpp"
#include "support/latex_compile.hpp"

using namespace qtutor;
using qtutor::testing::count_of;
using qtutor::testing::make_variant;
using qtutor::testing::sample_header;

namespace fs = std::filesystem;

namespace {

// The name the HTML documents must show as text, never run.
const std::string hostile_html = "<script>alert(1)</script> & \"Tom's\"";
const std::string hostile_html_escaped = "&lt;script&gt;alert(1)&lt;/script&gt; &amp; &quot;Tom&#39;s&quot;";

// The page without the contents of its <script> and <style> elements: the
// markup qtutor wrote around KaTeX. (A std::regex over the 600 kB of inline
// KaTeX would overflow the stack.)
std::string without_scripts_and_styles(const std::string& page) {
    std::string out;
    std::size_t pos = 0;
    while (true) {
        const std::size_t script = page.find("<script>", pos);
        const std::size_t style = page.find("<style>", pos);
        const std::size_t open = std::min(script, style);
        if (open == std::string::npos) break;
        const std::string close = open == script ? "</script>" : "</style>";
        const std::size_t end = page.find(close, open);
        if (end == std::string::npos) break;
        out.append(page, pos, open - pos);
        pos = end + close.size();
    }
    return out + page.substr(pos);
}

void for_each_step(const std::vector<Step>& steps, const std::function<void(const Step&)>& visit) {
    for (const auto& s : steps) {
        visit(s);
        for_each_step(s.substeps, visit);
    }
}

// Every formula of a solution (steps, substeps, answer, notes) as the element
// the page's script typesets.
std::vector<std::string> math_elements(const Solution& solution, const PrintOptions& options = {}) {
    std::vector<std::string> out;
    const auto visit = [&](const Step& s) {
        if (s.math) out.push_back(html_math(s.math, options));
    };
    for_each_step(solution.steps, visit);
    out.push_back(html_math(answer_expression(solution.answer), options));
    for_each_step(solution.notes, visit);
    return out;
}

SheetVariant all_sections(std::uint64_t seed, std::optional<Student> student = std::nullopt) {
    return make_variant(Difficulty::Medium, seed, 1, std::move(student));
}

} // namespace

TEST(HtmlText, EscapesTheFiveSpecialCharacters) {
    EXPECT_EQ(html_text(hostile_html), hostile_html_escaped);
    EXPECT_EQ(html_text("a && b <<>> ''"), "a &amp;&amp; b &lt;&lt;&gt;&gt; &#39;&#39;");
    EXPECT_EQ(html_text("q\u2081 \u2022 q\u2082 = \u221A2 $x$ \\frac"), "q\u2081 \u2022 q\u2082 = \u221A2 $x$ \\frac");
    EXPECT_EQ(html_text(""), "");
}

TEST(HtmlRenderer, MathElementHoldsTheLatexEscaped) {
    using qtutor::testing::num;
    const Expr fraction = ex::frac(num(1), num(2));
    EXPECT_EQ(html_math(fraction), "<span class=\"math\">\\frac{1}{2}</span>");
    EXPECT_EQ(html_math_tex("a < b & c"), "<span class=\"math\">a &lt; b &amp; c</span>");
}

TEST(HtmlRenderer, FragmentListsEveryStepFoldableWithItsFormula) {
    const Solution solution = qtutor::testing::product_solution();
    const std::string html = render_html_fragment(solution, {}, qtutor::testing::fixture_source());
    EXPECT_TRUE(html.starts_with("<details class=\"steps\" open>\n<summary>Worked steps (" +
                                 std::to_string(solution.steps.size()) + ")</summary>\n<ol>\n"))
        << html;
    int steps = 0;
    for_each_step(solution.steps, [&](const Step&) { ++steps; });
    EXPECT_EQ(count_of(html, "<li>"), static_cast<std::size_t>(steps));
    EXPECT_EQ(count_of(html, "</li>"), static_cast<std::size_t>(steps));
    EXPECT_EQ(count_of(html, "<ol>"), count_of(html, "</ol>"));
    EXPECT_EQ(count_of(html, "<ol>"), 2u); // the product's formula step has its dot and cross product inside
    EXPECT_EQ(count_of(html, "<span"), count_of(html, "</span>"));
    const std::vector<std::string> formulas = math_elements(solution);
    EXPECT_EQ(count_of(html, "<span class=\"math\">"), formulas.size());
    for (const auto& formula : formulas) EXPECT_NE(html.find(formula), std::string::npos) << formula;
    EXPECT_NE(html.find("<span class=\"phrase\">Dot product of the vector parts</span>"), std::string::npos);
    EXPECT_NE(html.find("<p class=\"answer\"><strong>Answer:</strong> "), std::string::npos);
}

TEST(HtmlRenderer, PhrasesAreEscapedAndNotesFollowTheAnswer) {
    Solution solution = qtutor::testing::norm_solution();
    solution.steps.front().phrase = "t.special";
    const std::string html = render_html_fragment(solution, {}, qtutor::testing::fixture_source());
    EXPECT_NE(html.find("Use *stars*, 50% &amp; $5 with q\u2081 \u2022 q\u2082"), std::string::npos) << html;
    const std::size_t answer = html.find("class=\"answer\"");
    const std::size_t note = html.find("<div class=\"note\">\n<p><em>Note:</em> ");
    ASSERT_NE(note, std::string::npos) << html;
    EXPECT_LT(answer, note);
}

TEST(HtmlPrompt, WordsEscapedAndOperandsAsMathElements) {
    const SheetVariant variant = make_variant(Difficulty::Easy, 3, 1, std::nullopt, {"product"});
    const Exercise& exercise = variant.items.front().exercise;
    const std::string html = render_prompt(exercise, PromptSyntax::Html);
    EXPECT_EQ(html.find('$'), std::string::npos) << html;
    // "q1 = {q1}": the name and its value are one formula.
    EXPECT_NE(html.find("<span class=\"math\">q_{1} = " +
                        html_text(print(prompt_operand(exercise.problem, "q1"), Syntax::Latex)) + "</span>"),
              std::string::npos)
        << html;
}

TEST(KatexAssets, Base64MatchesRfc4648) {
    EXPECT_EQ(base64(""), "");
    EXPECT_EQ(base64("f"), "Zg==");
    EXPECT_EQ(base64("fo"), "Zm8=");
    EXPECT_EQ(base64("foo"), "Zm9v");
    EXPECT_EQ(base64("foob"), "Zm9vYg==");
    EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
    EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
    EXPECT_EQ(base64(std::string("\xff\x00\xfe", 3)), "/wD+");
}

TEST(KatexAssets, StyleCarriesEveryFontInlineAsWoff2) {
    const std::string& style = katex_style();
    const std::size_t faces = count_of(style, "@font-face");
    EXPECT_GE(faces, 10u); // KaTeX 0.16 has 20: Main, Math, AMS, Size1-4, ...
    EXPECT_EQ(count_of(style, "url("), faces);
    EXPECT_EQ(count_of(style, "url(data:font/woff2;base64,d09GMg"), faces); // "wOF2", the WOFF2 signature
    EXPECT_EQ(style.find("url(fonts/"), std::string::npos);
    EXPECT_EQ(style.find("woff)"), std::string::npos);
    EXPECT_NE(style.find(".katex{"), std::string::npos);
    EXPECT_NE(katex_script().find("katex"), std::string::npos);
    EXPECT_EQ(katex_script().find("</script"), std::string::npos);
}

TEST(HtmlDocuments, HostileTextIsShownAsTextNeverAsMarkup) {
    const TemplateSet templates = TemplateSet::built_in();
    SheetHeader header = sample_header();
    header.title = hostile_html;
    header.school = hostile_html;
    const SheetVariant variant =
        make_variant(Difficulty::Easy, 7, 1, Student{"id\"><b>1", hostile_html}, {"norm", "rotation", "matrix"});
    const std::string worksheet = render_worksheet(header, variant, DocumentFormat::Html, templates);
    const std::string key = render_answer_key(header, variant, DocumentFormat::Html, templates);
    for (const std::string* shown : {&worksheet, &key}) {
        const std::string& page = *shown;
        EXPECT_EQ(page.find("<script>alert"), std::string::npos);
        EXPECT_EQ(page.find("Tom's"), std::string::npos);
        EXPECT_EQ(page.find("\"><b>"), std::string::npos);
        EXPECT_NE(page.find("<h1>" + hostile_html_escaped), std::string::npos);
        // <title> (title and student), <h1>, the header line (school), the student's name;
        // in the worksheet also its storage key (data-storage-key, which names the title).
        EXPECT_EQ(count_of(page, hostile_html_escaped), shown == &worksheet ? 6u : 5u);
        EXPECT_NE(page.find("id&quot;&gt;&lt;b&gt;1"), std::string::npos);
        EXPECT_NE(page.find("<title>" + hostile_html_escaped), std::string::npos);
        // KaTeX and the page's own, and in the worksheet the module of its answer boxes when built in.
        EXPECT_EQ(count_of(page, "<script>"), shown == &worksheet && practice_pages_available() ? 3u : 2u);
        EXPECT_EQ(count_of(page, "<b>"), 0u);
    }
}

TEST(HtmlDocuments, ControlCharactersAndBrokenUtf8DoNotReachThePage) {
    const TemplateSet templates = TemplateSet::built_in();
    SheetHeader header = sample_header();
    header.title = "Line one\n\nline two\t\x01\xff end";
    const SheetVariant variant = make_variant(Difficulty::Easy, 1, 1, std::nullopt, {"norm"});
    const std::string page = render_worksheet(header, variant, DocumentFormat::Html, templates);
    EXPECT_NE(page.find("<h1>Line one  line two  \uFFFD end</h1>"), std::string::npos);
}

TEST(HtmlDocuments, OverlongFormsAndSurrogatesAreBrokenUtf8Too) {
    // The one rule of core/base/utf8: each byte of a surrogate (ED A0 80) or of an
    // overlong form (E0 80 80, C0 AF) is one invalid byte.
    SheetHeader header = sample_header();
    header.title = "a\xed\xa0\x80" "b\xe0\x80\x80" "c\xc0\xaf" "d";
    const SheetVariant variant = make_variant(Difficulty::Easy, 1, 1, std::nullopt, {"norm"});
    const std::string page = render_worksheet(header, variant, DocumentFormat::Html, TemplateSet::built_in());
    EXPECT_NE(page.find("<h1>a\uFFFD\uFFFD\uFFFDb\uFFFD\uFFFD\uFFFDc\uFFFD\uFFFDd</h1>"), std::string::npos);
}

TEST(HtmlDocuments, AnswerKeyHoldsEveryFormulaAsTexInAMathElement) {
    const TemplateSet templates = TemplateSet::built_in();
    const SheetVariant variant = all_sections(11);
    const std::string page = render_answer_key(sample_header(), variant, DocumentFormat::Html, templates);
    const std::string markup = without_scripts_and_styles(page);
    std::size_t formulas = 0;
    std::size_t from = 0;
    for (const auto& item : variant.items) {
        const std::string prompt = render_prompt(item.exercise, PromptSyntax::Html);
        formulas += count_of(prompt, "<span class=\"math\">");
        const std::size_t at = markup.find("<p class=\"prompt\">" + prompt + "</p>", from);
        ASSERT_NE(at, std::string::npos) << item.exercise.id;
        // The solution's formulas follow its prompt, in order, before the next exercise.
        std::size_t pos = at;
        for (const auto& formula : math_elements(item.solution)) {
            pos = markup.find(formula, pos);
            ASSERT_NE(pos, std::string::npos) << item.exercise.id << ": " << formula;
            ++formulas;
        }
        from = pos;
    }
    std::size_t rules = 0;
    for (std::size_t at = markup.find("<p class=\"rule\">"); at != std::string::npos; at = markup.find("<p class=\"rule\">", at + 1)) {
        rules += count_of(markup.substr(at, markup.find("</p>", at) - at), "<span class=\"math\">");
    }
    EXPECT_GT(rules, 0u);
    EXPECT_EQ(count_of(markup, "<span class=\"math\">"), formulas + rules);
    // Math is marked by its element, never by TeX delimiters.
    EXPECT_EQ(markup.find('$'), std::string::npos);
    EXPECT_EQ(markup.find("\\("), std::string::npos);
    // One <details> per exercise with steps, every element closed.
    EXPECT_EQ(count_of(markup, "<article"), variant.items.size());
    EXPECT_EQ(count_of(markup, "</article>"), variant.items.size());
    EXPECT_EQ(count_of(markup, "<details"), count_of(markup, "</details>"));
    EXPECT_GE(count_of(markup, "<details class=\"steps\" open>"), variant.items.size() - 2);
    EXPECT_EQ(count_of(markup, "<span"), count_of(markup, "</span>"));
    EXPECT_EQ(count_of(markup, "<ol>"), count_of(markup, "</ol>"));
    EXPECT_EQ(count_of(markup, "<li>"), count_of(markup, "</li>"));
    EXPECT_NE(page.find("@media print"), std::string::npos);
    EXPECT_NE(page.find("beforeprint"), std::string::npos);
    EXPECT_NE(page.find("katex.render("), std::string::npos);
    EXPECT_NE(page.find("throwOnError: false"), std::string::npos);
}

TEST(HtmlDocuments, WorksheetHasRoomToWorkAndNoSolutions) {
    const TemplateSet templates = TemplateSet::built_in();
    const SheetVariant variant = all_sections(5, Student{"s-17", "Ada Lovelace"});
    const std::string page = render_worksheet(sample_header(), variant, DocumentFormat::Html, templates);
    const std::string markup = without_scripts_and_styles(page);
    EXPECT_TRUE(page.starts_with("<!DOCTYPE html>\n<html lang=\"en\">\n")) << page.substr(0, 60);
    EXPECT_NE(markup.find("<p class=\"header-line\">Springfield High \u2014 Math 101 \u2014 2024-05-01</p>"), std::string::npos);
    EXPECT_NE(markup.find("Name: <span class=\"filled\">Ada Lovelace</span>"), std::string::npos);
    EXPECT_NE(markup.find("Student ID: <span class=\"filled\">s-17</span>"), std::string::npos);
    int total = 0;
    for (const auto& item : variant.items) total += item.points;
    EXPECT_NE(markup.find("/ " + std::to_string(total) + "</span>"), std::string::npos);
    EXPECT_EQ(count_of(markup, "<div class=\"work\" style=\"--lines: "), variant.items.size());
    EXPECT_EQ(markup.find("class=\"steps\""), std::string::npos);
    EXPECT_EQ(markup.find("Answer:"), std::string::npos);
    EXPECT_EQ(markup.find('$'), std::string::npos);
    for (std::size_t i = 0; i < variant.items.size(); ++i) {
        const std::string points = std::to_string(variant.items[i].points);
        EXPECT_NE(markup.find("<h3>Exercise " + std::to_string(i + 1) + " <span class=\"points\">(" + points + " points)</span></h3>"),
                  std::string::npos);
    }
}

TEST(HtmlDocuments, SameInputsGiveTheSameBytes) {
    const TemplateSet templates = TemplateSet::built_in();
    const std::string first = render_answer_key(sample_header(), all_sections(21), DocumentFormat::Html, templates);
    const std::string again = render_answer_key(sample_header(), all_sections(21), DocumentFormat::Html, templates);
    EXPECT_EQ(first, again);
    EXPECT_NE(first, render_answer_key(sample_header(), all_sections(22), DocumentFormat::Html, templates));
}

TEST(HtmlDocuments, TemplatesOfAnHtmlFolderReplaceTheBuiltInOnes) {
    const fs::path folder = qtutor::testing::scratch_folder("templates-html");
    fs::create_directories(folder / "html");
    std::ofstream(folder / "html/answer-key.mustache", std::ios::binary)
        << "{{title}}|{{#sections}}{{#items}}{{number}}:{{{answer}}};{{/items}}{{/sections}}";
    const TemplateSet templates = TemplateSet::from_directory(folder);
    SheetHeader header = sample_header();
    header.title = "A & B";
    const SheetVariant variant = make_variant(Difficulty::Easy, 4, 1, std::nullopt, {"norm"});
    const std::string page = render_answer_key(header, variant, DocumentFormat::Html, templates);
    EXPECT_EQ(page, "A &amp; B|1:" + html_math(answer_expression(variant.items.front().solution.answer)) + ";");
    // The worksheet stays built in.
    EXPECT_TRUE(render_worksheet(header, variant, DocumentFormat::Html, templates).starts_with("<!DOCTYPE html>"));
}
