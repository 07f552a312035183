#pragma once

// Every renderer of a worked solution, for callers that offer all formats:
// render_text, render_markdown, render_latex_fragment, render_latex_document
// and solution_json, each a pure function of the Solution, the PrintOptions
// and the phrase source.
#include "qtutor/render/solution/json_renderer.hpp"
#include "qtutor/render/solution/latex_renderer.hpp"
#include "qtutor/render/solution/markdown_renderer.hpp"
#include "qtutor/render/solution/text_renderer.hpp"

namespace qtutor {

// The print options `qtutor solve` shows a solution with: decimals in, decimals out
// (a problem typed with decimals, unless `fractions`), with 6 places for a decimal
// answer that does not terminate: more than the 4 of an approximate step, since the
// operands' own digits say the user wants them.
inline PrintOptions solve_print_options(const Solution& solution, bool rationalize, bool fractions) {
    PrintOptions options;
    options.rationalize = rationalize;
    if (solution.problem.written_in_decimals && !fractions) {
        options.decimal_numbers = true;
        options.decimals = 6;
    }
    return options;
}

} // namespace qtutor
