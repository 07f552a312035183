#pragma once

#include <string>
#include <vector>

#include "qtutor/core/model/expr.hpp"
#include "qtutor/core/math/number.hpp"

namespace qtutor {

// The three ways an expression tree is written: Unicode text for the terminal,
// LaTeX math (without the surrounding $…$), and plain ASCII.
enum class Syntax { Unicode, Latex, Ascii };

// Choices a reader can make about how numbers look; the values never change.
struct PrintOptions {
    bool rationalize = false; // write RootInDenominator numbers in textbook form: √7/7, not 1/√7
    int decimals = 4;         // places of an approximate number
    int degree_decimals = 2;  // places of an approximate number inside a Degrees node: 65.91°
    bool latex_breaks = true; // LaTeX: \allowbreak after top-level relations and commas (MathJax 3 lacks it)
    bool block_matrices = false; // render_text: matrices as multi-line blocks (print_block)
    // Decimals in, decimals out: exact fractions whose denominators have no prime but 2
    // and 5 print as decimals (−76.885953), and an answer with any other value is shown
    // as "≈" decimals to `decimals` places (answer_expression).
    bool decimal_numbers = false;
};

// The expression in the given syntax, on one line; an empty Expr gives "".
// Throws std::logic_error for a malformed tree (a node without its operands).
std::string print(const Expr& e, Syntax syntax, const PrintOptions& options = {});

// The expression as terminal lines: print() on one line, except that matrices
// and determinants stand as blocks with aligned columns, the rest of the
// formula on their middle row. LaTeX gives its one line. Throws like print().
std::vector<std::string> print_block(const Expr& e, Syntax syntax, const PrintOptions& options = {});

// One number as a leaf of the tree would print it.
std::string print_number(const Number& n, NumberForm form, Syntax syntax, const PrintOptions& options = {});

} // namespace qtutor
