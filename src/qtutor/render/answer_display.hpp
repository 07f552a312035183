#pragma once

#include "qtutor/core/expr.hpp"
#include "qtutor/core/solution.hpp"

namespace qtutor {

// The final line of an answer: its display, or, when a solver left that empty,
// the values laid out by shape ([w, x, y, z], (x, y, z), 45°, a matrix, "a, (x, y, z)").
// Throws std::logic_error when the values do not fit the shape.
Expr answer_expression(const Answer& answer);

// How many values an answer of the shape holds: 1, 1, 4, 3, 9, 4.
std::size_t answer_value_count(AnswerShape shape);

// The shape's name in JSON: "scalar", "angle", "quaternion", "vector", "matrix", "parts".
const char* answer_shape_name(AnswerShape shape);

} // namespace qtutor
