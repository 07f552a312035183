// Issue 17: in matrices of fractions a row's denominators touched the next
// row's numerators. Measured on the typeset page: pdflatex sets the printer's
// matrix, pdftotext -bbox gives each number's box, and the gap between one
// row's denominators and the next row's numerators must be visible.
#include <algorithm>
#include <iostream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qtutor/core/model/expr.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "support/latex_compile.hpp"
#include "support/required_tool.hpp"
#include "support/run_process.hpp"

using namespace qtutor;
using qtutor::testing::compile_latex;
using qtutor::testing::find_on_path;
using qtutor::testing::run_process;

namespace {

struct WordBox {
    double top = 0;    // pdftotext's yMin: y grows down the page
    double bottom = 0; // yMax
};

// Every word of the PDF with its box, by its text.
std::map<std::string, WordBox> word_boxes(const std::string& bbox_html) {
    std::map<std::string, WordBox> boxes;
    const std::regex word(R"re(<word xMin="[-0-9.]+" yMin="([-0-9.]+)" xMax="[-0-9.]+" yMax="([-0-9.]+)">([^<]*)</word>)re");
    for (auto it = std::sregex_iterator(bbox_html.begin(), bbox_html.end(), word); it != std::sregex_iterator(); ++it) {
        boxes[(*it)[3]] = {std::stod((*it)[1]), std::stod((*it)[2])};
    }
    return boxes;
}

// A 3×3 matrix whose cell (r, c) is (1000 + 10r + c)/(9000 + 10r + c), so that
// every number on the page says where it is.
Expr marked_matrix() {
    std::vector<Expr> cells;
    for (int r = 1; r <= 3; ++r) {
        for (int c = 1; c <= 3; ++c) cells.push_back(ex::frac(ex::num(Number(1000 + 10 * r + c)), ex::num(Number(9000 + 10 * r + c))));
    }
    return ex::matrix(3, 3, std::move(cells));
}

// The smallest gap, in points, between row r's denominators and row r + 1's numerators.
double smallest_row_gap(const std::string& matrix_latex, const std::string& stem) {
    const auto pdflatex = find_on_path("pdflatex");
    const auto pdftotext = find_on_path("pdftotext");
    if (!pdflatex || !pdftotext) return -1000;
    const auto run = compile_latex(*pdflatex,
                                   "\\documentclass{article}\n\\usepackage{amsmath}\n\\begin{document}\n\\[ " + matrix_latex +
                                       " \\]\n\\end{document}\n",
                                   stem);
    EXPECT_EQ(run.status, 0) << run.log;
    const auto text = run_process(pdftotext->string(), {"-bbox", run.pdf.string(), "-"});
    EXPECT_EQ(text.status, 0) << text.err;
    const auto boxes = word_boxes(text.out);
    double smallest = 1e9;
    for (int r = 1; r <= 2; ++r) {
        for (int c = 1; c <= 3; ++c) {
            for (int c2 = 1; c2 <= 3; ++c2) {
                const auto denominator = boxes.find(std::to_string(9000 + 10 * r + c));
                const auto numerator = boxes.find(std::to_string(1000 + 10 * (r + 1) + c2));
                EXPECT_TRUE(denominator != boxes.end() && numerator != boxes.end()) << text.out;
                if (denominator == boxes.end() || numerator == boxes.end()) return -1000;
                smallest = std::min(smallest, numerator->second.top - denominator->second.bottom);
            }
        }
    }
    return smallest;
}

} // namespace

TEST(MatrixSpacing, RowsOfFractionsDoNotTouchOnThePage) {
    QTUTOR_REQUIRE_TOOL(find_on_path("pdflatex"), "pdflatex");
    QTUTOR_REQUIRE_TOOL(find_on_path("pdftotext"), "pdftotext");
    const std::string printed = print(marked_matrix(), Syntax::Latex);
    ASSERT_NE(printed.find("\\\\[1ex]"), std::string::npos) << printed;
    const double gap = smallest_row_gap(printed, "matrix-spacing");
    EXPECT_GT(gap, 2.0) << printed;
    std::cout << "[ rows ] " << gap << " pt between rows of fractions\n";
    // At LaTeX's default row spacing the same matrix's rows touch: the measure sees it.
    std::string tight = printed;
    for (std::size_t at = tight.find("\\\\[1ex]"); at != std::string::npos; at = tight.find("\\\\[1ex]", at)) tight.replace(at, 7, "\\\\");
    EXPECT_LT(smallest_row_gap(tight, "matrix-spacing-tight"), 1.0);
    // A matrix of integers keeps the default spacing.
    EXPECT_EQ(print(ex::matrix(2, 2, {ex::num(Number(1)), ex::num(Number(0)), ex::num(Number(0)), ex::num(Number(1))}), Syntax::Latex),
              "\\begin{bmatrix} 1 & 0 \\\\ 0 & 1 \\end{bmatrix}");
}
