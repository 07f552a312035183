#pragma once

#include <vector>

#include "qtutor/core/model/expr.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/render/print/expr_printer.hpp"

namespace qtutor {

// The final line of an answer: its display, or, when a solver left that empty,
// the values laid out by shape ([w, x, y, z], (x, y, z), 45°, a matrix, "a, (x, y, z)").
// With options.decimal_numbers, an answer with a value that is not a terminating
// decimal is shown as "label ≈ [decimals], to N decimal places" instead.
// Throws std::logic_error when the values do not fit the shape.
Expr answer_expression(const Answer& answer, const PrintOptions& options = {});

// Number leaves laid out by shape: [w, x, y, z], (x, y, z), 45°, a 3×3 matrix,
// "a, (x, y, z)". Throws std::logic_error when their count does not fit the shape.
Expr shaped_literal(AnswerShape shape, std::vector<Expr> leaves);

// The shape's name in JSON: "scalar", "angle", "quaternion", "vector", "matrix", "parts".
const char* answer_shape_name(AnswerShape shape);

} // namespace qtutor
