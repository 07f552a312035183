#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "qtutor/core/base/utf8.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/catalog/phrase_catalog.hpp"
#include "qtutor/render/solution/solution_renderer.hpp"
#include "qtutor/render/text/markdown_text.hpp"
#include "render/solution_fixtures.hpp"
#include "support/required_tool.hpp"

using namespace qtutor;
using namespace qtutor::testing;

TEST(RenderText, StepsAnswerAndNote) {
    EXPECT_EQ(render_text(norm_solution(), {}, fixture_source()),
              "Norm of a quaternion (section 2)\n"
              "Given: q = [1, 0, 2, −3]\n"
              "\n"
              "1. Add the squares of the four components\n"
              "   N(q) = 1² + 0² + 2² + (−3)² = 1 + 0 + 4 + 9 = 14\n"
              "\n"
              "Answer: N(q) = 14\n"
              "\n"
              "Note: The length is the root of the norm\n"
              "      L(q) = √N(q) = √14\n");
}

TEST(RenderText, SubstepsAreNumberedAndIndentedFurther) {
    EXPECT_EQ(render_text(product_solution(), {}, fixture_source()),
              "Product of two quaternions (section 5.c)\n"
              "Given: q₁ = [2, 1, 0, 1], q₂ = [3, 1, 2, 1]\n"
              "\n"
              "1. Substitute the parts into the formula\n"
              "   q₁q₂ = [(2)(3) − v⃗₁ • v⃗₂, 2v⃗₂ + 3v⃗₁ + v⃗₁ × v⃗₂]\n"
              "   1.1 Dot product of the vector parts\n"
              "       v⃗₁ • v⃗₂ = 2\n"
              "   1.2 Cross product of the vector parts\n"
              "       v⃗₁ × v⃗₂ = (−2, 0, 2)\n"
              "2. Put the pieces together\n"
              "   q₁q₂ = [4, 3, 4, 7]\n"
              "\n"
              "Answer: q₁q₂ = [4, 3, 4, 7]\n");
}

TEST(RenderText, LongPhrasesWrapUnderThemselvesAndMathDoesNot) {
    Solution s = norm_solution();
    s.steps[0].phrase = "t.long";
    s.notes.clear();
    const std::string text = render_text(s, {}, fixture_source());
    std::istringstream lines(text);
    std::string line;
    std::vector<std::string> all;
    while (std::getline(lines, line)) all.push_back(line);
    ASSERT_GE(all.size(), 6u);
    EXPECT_EQ(all[3], "1. A phrase long enough that it cannot fit on one line of eighty columns, so the");
    EXPECT_EQ(all[4], "   text renderer has to wrap it under itself");
    EXPECT_EQ(all[5], "   N(q) = 1² + 0² + 2² + (−3)² = 1 + 0 + 4 + 9 = 14");
    for (const auto& l : all) EXPECT_LE(display_width(l), 80u) << l;
}

TEST(RenderText, ApproximateAnswerAndRationalizeOption) {
    EXPECT_EQ(render_text(angle_solution(), {}, fixture_source()),
              "Angle between two quaternions (section 7)\n"
              "\n"
              "1. The angle is the inverse cosine of the dot product\n"
              "   θ = cos⁻¹(1/√6) ≈ 65.91°\n"
              "\n"
              "Answer: θ ≈ 65.91°\n");
    PrintOptions rationalized;
    rationalized.rationalize = true;
    EXPECT_NE(render_text(angle_solution(), rationalized, fixture_source()).find("θ = cos⁻¹(√6/6) ≈ 65.91°"), std::string::npos);
}

TEST(RenderText, AnswerWithoutDisplayIsLaidOutFromItsValues) {
    Solution s = product_solution();
    s.answer.display = Expr();
    const std::string text = render_text(s, {}, fixture_source());
    EXPECT_NE(text.find("\nAnswer: [4, 3, 4, 7]\n"), std::string::npos);
}

TEST(RenderText, MatricesAsBlocksWhenAsked) {
    Solution s = norm_solution();
    s.notes.clear();
    const Expr identity = ex::matrix(3, 3, {num(1), num(0), num(0), num(0), num(1), num(0), num(0), num(0), num(1)});
    s.answer = Answer{AnswerShape::Matrix, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {}, ex::equals({ex::sym("R"), identity})};
    EXPECT_NE(render_text(s, {}, fixture_source()).find("\nAnswer: R = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n"), std::string::npos);
    PrintOptions blocks;
    blocks.block_matrices = true;
    const std::string text = render_text(s, blocks, fixture_source());
    EXPECT_TRUE(text.ends_with("\nAnswer:\n"
                               "       ⎡1  0  0⎤\n"
                               "   R = ⎢0  1  0⎥\n"
                               "       ⎣0  0  1⎦\n"))
        << text;
}

TEST(RenderTitle, FallsBackToTheKindSummary) {
    const PhraseSource without_titles = [](std::string_view key) -> std::optional<std::string> {
        if (key.starts_with("kind.")) return std::nullopt;
        return fixture_source()(key);
    };
    const std::string text = render_text(norm_solution(), {}, without_titles);
    EXPECT_EQ(text.substr(0, text.find('\n')), "Norm N(q) = a² + x² + y² + z² (section 2)");
    // With the real catalog: its phrase when content/phrases.json has one.
    Solution s = norm_solution();
    const std::string expected = has_phrase("kind.norm") ? std::string(phrase("kind.norm")) : "Norm N(q) = a² + x² + y² + z²";
    EXPECT_EQ(solution_title(s, catalog_phrase), expected);
}

TEST(RenderErrors, UnknownPhraseKeysAreReportedInEveryFormat) {
    Solution s = norm_solution();
    s.steps[0].phrase = "no.such.phrase";
    EXPECT_THROW(render_text(s, {}, fixture_source()), std::logic_error);
    EXPECT_THROW(render_markdown(s, {}, fixture_source()), std::logic_error);
    EXPECT_THROW(render_latex_fragment(s, {}, fixture_source()), std::logic_error);
    EXPECT_THROW(solution_json(s, {}, fixture_source()), std::logic_error);
    try {
        render_text(s, {}, fixture_source());
    } catch (const std::logic_error& e) {
        EXPECT_NE(std::string(e.what()).find("no.such.phrase"), std::string::npos);
    }
}

TEST(RenderMarkdown, NumberedListWithDollarMathAndNestedSubsteps) {
    EXPECT_EQ(render_markdown(product_solution(), {}, fixture_source()),
              "## Product of two quaternions (section 5.c)\n"
              "\n"
              "**Given:** $q_{1} = [2, 1, 0, 1], q_{2} = [3, 1, 2, 1]$\n"
              "\n"
              "1. Substitute the parts into the formula\\\n"
              "   $q_{1}q_{2} = [(2)(3) - \\vec{v}_ {1} \\bullet \\vec{v}_ {2}, 2\\vec{v}_ {2} + 3\\vec{v}_ {1} + \\vec{v}_ {1} "
              "\\times \\vec{v}_ {2}]$\n"
              "   1. Dot product of the vector parts\\\n"
              "      $\\vec{v}_ {1} \\bullet \\vec{v}_ {2} = 2$\n"
              "   2. Cross product of the vector parts\\\n"
              "      $\\vec{v}_ {1} \\times \\vec{v}_ {2} = (-2, 0, 2)$\n"
              "2. Put the pieces together\\\n"
              "   $q_{1}q_{2} = [4, 3, 4, 7]$\n"
              "\n"
              "**Answer:** $q_{1}q_{2} = [4, 3, 4, 7]$\n");
}

TEST(RenderMarkdown, NotesAndEscapedPhrases) {
    Solution s = norm_solution();
    s.steps[0].phrase = "t.special";
    const std::string md = render_markdown(s, {}, fixture_source());
    // The phrase's Unicode math as one $…$ span; the words escaped.
    EXPECT_NE(md.find("1. Use \\*stars\\*, 50% \\& \\$5 with $q_{1} \\bullet q_{2}$\\\n"), std::string::npos) << md;
    EXPECT_NE(md.find("\n**Note:** The length is the root of the norm\\\n$L(q) = \\sqrt{N(q)} = \\sqrt{14}$\n"), std::string::npos) << md;
}

// What CommonMark would read as syntax is spelled so that it is not, in LaTeX
// that typesets the same (tests/markdown runs pandoc, cmark-gfm and KaTeX on it).
TEST(MarkdownMath, SpellsWhatCommonMarkWouldTakeAsSyntaxInLatexThatTypesetsTheSame) {
    EXPECT_EQ(markdown_math("\\begin{bmatrix} 1 & 0 \\\\ 0 & 1 \\end{bmatrix}"),
              "$\\begin{bmatrix} 1 & 0 \\cr 0 & 1 \\end{bmatrix}$");
    EXPECT_EQ(markdown_math("R = \\begin{bmatrix} \\frac{1}{2} \\\\[1ex] 3 \\end{bmatrix}"),
              "$\\def\\arraystretch{1.5}R = \\begin{bmatrix} \\frac{1}{2} \\cr 3 \\end{bmatrix}$");
    EXPECT_EQ(markdown_math("\\hat{v} = \\frac{\\vec{v}}{\\|\\vec{v}\\|}"), "$\\hat{v} = \\frac{\\vec{v}}{\\Vert\\vec{v}\\Vert}$");
    EXPECT_EQ(markdown_math("2\\cos^{-1}(|q_{1} \\bullet q_{2}|)"), "$2\\cos^{-1}(\\vert q_{1} \\bullet q_{2}\\vert)$");
    EXPECT_EQ(markdown_math("q\\,[0, \\vec{v}]\\,\\tilde{q}\\;x\\!y"),
              "$q\\thinspace[0, \\vec{v}]\\thinspace\\tilde{q}\\thickspace x\\negthinspace y$");
    EXPECT_EQ(markdown_math("\\{a\\}"), "$\\lbrace a\\rbrace$");
    // An _ after } could open emphasis with a later one; after a letter it cannot.
    EXPECT_EQ(markdown_math("\\vec{v}_{1} + q_{2} + x_1"), "$\\vec{v}_ {1} + q_{2} + x_1$");
    EXPECT_EQ(markdown_math("a<b, c &d, [1, 2](3)"), "$a< b, c & d, [1, 2] (3)$");
    EXPECT_EQ(markdown_math(" N(q) = \\allowbreak 36 "), "$N(q) = 36$");
}

TEST(MarkdownText, SetsTheUnicodeMathOfPhrasesAsDollarMath) {
    EXPECT_EQ(markdown_text("A rotation by θ about the axis v⃗"), "A rotation by $\\theta$ about the axis $\\vec{v}$");
    EXPECT_EQ(markdown_text("q₁ • q₂ and q⁻¹ = q̃/N(q)"), "$q_{1} \\bullet q_{2}$ and $q^{-1}$ = $\\tilde{q}$/N(q)");
    // pandoc ends no $…$ before a digit: the digit goes inside.
    EXPECT_EQ(markdown_text("√2 [x] *a* −1"), "$\\surd2$ \\[x\\] \\*a\\* $-1$");
    // User text keeps its characters; only Markdown's are escaped.
    EXPECT_EQ(markdown_inline_text("θ q₁ *x* 2^3"), "θ q₁ \\*x\\* 2\\^3");
}

TEST(RenderLatex, FragmentIsAnEnumerateWithInlineMath) {
    EXPECT_EQ(render_latex_fragment(product_solution(), {}, fixture_source()),
              "\\begin{enumerate}\n"
              "\\item Substitute the parts into the formula\\\\\n"
              "  \\(q_{1}q_{2} = \\allowbreak [(2)(3) - \\vec{v}_{1} \\bullet \\vec{v}_{2}, 2\\vec{v}_{2} + 3\\vec{v}_{1} + "
              "\\vec{v}_{1} \\times \\vec{v}_{2}]\\)\n"
              "  \\begin{enumerate}\n"
              "  \\item Dot product of the vector parts\\\\\n"
              "    \\(\\vec{v}_{1} \\bullet \\vec{v}_{2} = \\allowbreak 2\\)\n"
              "  \\item Cross product of the vector parts\\\\\n"
              "    \\(\\vec{v}_{1} \\times \\vec{v}_{2} = \\allowbreak (-2, 0, 2)\\)\n"
              "  \\end{enumerate}\n"
              "\\item Put the pieces together\\\\\n"
              "  \\(q_{1}q_{2} = \\allowbreak [4, 3, 4, 7]\\)\n"
              "\\end{enumerate}\n"
              "\\noindent\\textbf{Answer:} \\(q_{1}q_{2} = \\allowbreak [4, 3, 4, 7]\\)\n");
}

TEST(RenderLatex, PhrasesAreEscapedForTextMode) {
    Solution s = norm_solution();
    s.steps[0].phrase = "t.special";
    const std::string tex = render_latex_fragment(s, {}, fixture_source());
    EXPECT_NE(tex.find("\\item Use *stars*, 50\\% \\& \\$5 with q$_{1}$ $\\bullet$ q$_{2}$\\\\\n"), std::string::npos) << tex;
    EXPECT_NE(tex.find("\\noindent\\textit{Note:} The length is the root of the norm\\\\\n\\(L(q)"), std::string::npos) << tex;
}

TEST(RenderLatex, DocumentIsStandalone) {
    const std::string doc = render_latex_document(product_solution(), {}, fixture_source());
    EXPECT_TRUE(doc.starts_with("\\documentclass{article}\n\\usepackage{amsmath}\n\\usepackage{amssymb}\n\\begin{document}\n"));
    EXPECT_NE(doc.find("\\section*{Product of two quaternions (section 5.c)}\n"), std::string::npos);
    EXPECT_NE(doc.find("\\noindent\\textbf{Given:} \\(q_{1} = \\allowbreak [2, 1, 0, 1], \\allowbreak q_{2} = \\allowbreak "
                       "[3, 1, 2, 1]\\)\n"),
              std::string::npos);
    EXPECT_NE(doc.find(render_latex_fragment(product_solution(), {}, fixture_source())), std::string::npos);
    EXPECT_TRUE(doc.ends_with("\\end{document}\n"));
    EXPECT_EQ(doc.find("\\usepackage", doc.find("amssymb")), std::string::npos) << "only amsmath and amssymb";
}

TEST(RenderJson, ShapeOfAQuaternionAnswerAndNestedSteps) {
    const nlohmann::json j = solution_json(product_solution(), {}, fixture_source());
    EXPECT_EQ(j["kind"], "product");
    EXPECT_EQ(j["section"], "5.c");
    EXPECT_EQ(j["title"], "Product of two quaternions");
    EXPECT_EQ(j["given"]["text"], "q₁ = [2, 1, 0, 1], q₂ = [3, 1, 2, 1]");
    // JSON readers typeset LaTeX themselves: no line-break hints.
    EXPECT_EQ(j["given"]["latex"], "q_{1} = [2, 1, 0, 1], q_{2} = [3, 1, 2, 1]");
    EXPECT_EQ(j["given"]["ascii"], "q_1 = [2, 1, 0, 1], q_2 = [3, 1, 2, 1]");
    ASSERT_EQ(j["steps"].size(), 2u);
    EXPECT_EQ(j["steps"][0]["phrase_key"], "t.formula");
    EXPECT_EQ(j["steps"][0]["phrase"], "Substitute the parts into the formula");
    ASSERT_EQ(j["steps"][0]["steps"].size(), 2u);
    EXPECT_EQ(j["steps"][0]["steps"][1]["text"], "v⃗₁ × v⃗₂ = (−2, 0, 2)");
    EXPECT_EQ(j["steps"][0]["steps"][1]["ascii"], "v_1 x v_2 = (-2, 0, 2)");
    EXPECT_EQ(j["steps"][1]["steps"], nlohmann::json::array());
    EXPECT_EQ(j["answer"]["shape"], "quaternion");
    EXPECT_EQ(j["answer"]["text"], "q₁q₂ = [4, 3, 4, 7]");
    EXPECT_EQ(j["answer"]["value"], nlohmann::json::parse("[4.0, 3.0, 4.0, 7.0]"));
    EXPECT_EQ(j["answer"]["exact"], nlohmann::json::parse(R"(["4", "3", "4", "7"])"));
    EXPECT_EQ(j["answer"]["approximate"], false);
    EXPECT_EQ(j["notes"], nlohmann::json::array());
}

TEST(RenderJson, ApproximateAngleAndStepsWithoutMath) {
    Solution s = angle_solution();
    s.steps.push_back({"t.result", Expr(), {}});
    const nlohmann::json j = solution_json(s, {}, fixture_source());
    EXPECT_EQ(j["answer"]["shape"], "angle");
    EXPECT_NEAR(j["answer"]["value"].get<double>(), 65.905157447889, 1e-9);
    EXPECT_EQ(j["answer"]["exact"], "65.91");
    EXPECT_EQ(j["answer"]["approximate"], true);
    EXPECT_EQ(j["answer"]["latex"], "\\theta \\approx 65.91^{\\circ}");
    EXPECT_EQ(j["given"]["text"], nullptr);
    EXPECT_EQ(j["steps"][1]["text"], nullptr);
    EXPECT_EQ(j["steps"][1]["phrase"], "Put the pieces together");
}

TEST(RenderJson, ExactStringsAndEveryShape) {
    Solution s = norm_solution();
    const Number half_root2 = Exact::sqrt_of(2, Rational(1, 2));
    const Number cos15 = Exact::sqrt_of(6, Rational(1, 4)) + Exact::sqrt_of(2, Rational(1, 4));
    s.answer = Answer{AnswerShape::Parts, {half_root2, Rational(-1, 3), cos15, Number(0)}, {}, Expr()};
    nlohmann::json j = solution_json(s, {}, fixture_source());
    EXPECT_EQ(j["answer"]["shape"], "parts");
    EXPECT_EQ(j["answer"]["exact"], nlohmann::json::parse(R"({"real": "sqrt(2)/2", "vector": ["-1/3", "(sqrt(6) + sqrt(2))/4", "0"]})"));
    EXPECT_NEAR(j["answer"]["value"]["real"].get<double>(), 0.7071067811865476, 1e-12);
    EXPECT_NEAR(j["answer"]["value"]["vector"][1].get<double>(), 0.9659258262890683, 1e-12);
    EXPECT_EQ(j["answer"]["text"], "√2/2, (−1/3, (√6 + √2)/4, 0)");

    const Number root3_half = Exact::sqrt_of(3, Rational(1, 2));
    s.answer = Answer{AnswerShape::Matrix,
                      {Rational(1, 2), -root3_half, Number(0), root3_half, Rational(1, 2), Number(0), Number(0), Number(0), Number(1)},
                      {},
                      Expr()};
    j = solution_json(s, {}, fixture_source());
    EXPECT_EQ(j["answer"]["shape"], "matrix");
    EXPECT_EQ(j["answer"]["exact"],
              nlohmann::json::parse(R"([["1/2", "-sqrt(3)/2", "0"], ["sqrt(3)/2", "1/2", "0"], ["0", "0", "1"]])"));
    EXPECT_DOUBLE_EQ(j["answer"]["value"][0][0].get<double>(), 0.5);
    EXPECT_EQ(j["answer"]["text"], "[[1/2, −√3/2, 0], [√3/2, 1/2, 0], [0, 0, 1]]");

    s.answer = Answer{AnswerShape::Vector, {Number(0), Number(-2), Number(1)}, {}, Expr()};
    j = solution_json(s, {}, fixture_source());
    EXPECT_EQ(j["answer"]["value"], nlohmann::json::parse("[0.0, -2.0, 1.0]"));
    EXPECT_EQ(j["answer"]["text"], "(0, −2, 1)");

    s.answer = Answer{AnswerShape::Scalar, {Number(14)}, {}, Expr()};
    j = solution_json(s, {}, fixture_source());
    EXPECT_EQ(j["answer"]["value"], 14.0);
    EXPECT_EQ(j["answer"]["exact"], "14");
    ASSERT_EQ(j["notes"].size(), 1u);
    EXPECT_EQ(j["notes"][0]["text"], "L(q) = √N(q) = √14");

    s.answer = Answer{AnswerShape::Vector, {Number(1)}, {}, Expr()};
    EXPECT_THROW(solution_json(s, {}, fixture_source()), std::logic_error);
    EXPECT_THROW(render_text(s, {}, fixture_source()), std::logic_error);
}

namespace {

// Compiles a LaTeX document with pdflatex in a fresh folder; true on success.
bool pdflatex_compiles(const std::string& document, const std::string& name, std::string& log) {
    const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / ("qtutor_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "doc.tex") << document;
    const std::string command = "cd '" + dir.string() + "' && pdflatex -interaction=nonstopmode -halt-on-error doc.tex > doc.out 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(dir / "doc.out");
    std::stringstream text;
    text << in.rdbuf();
    log = text.str();
    return status == 0 && std::filesystem::exists(dir / "doc.pdf");
}

bool have_pdflatex() { return std::system("pdflatex --version > /dev/null 2>&1") == 0; }

} // namespace

TEST(RenderLatex, DocumentCompilesWithPdflatex) {
    QTUTOR_REQUIRE_TOOL(have_pdflatex(), "pdflatex");
    Solution s = product_solution();
    s.notes = norm_solution().notes;
    s.steps.push_back({"t.special", ex::text("50% of $x & #y_{z}^~\\"), {}});
    std::string log;
    EXPECT_TRUE(pdflatex_compiles(render_latex_document(s, {}, fixture_source()), "product", log)) << log;
}
