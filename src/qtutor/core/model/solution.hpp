#pragma once

#include <string>
#include <vector>

#include "qtutor/core/model/answer_shape.hpp"
#include "qtutor/core/model/expr.hpp"
#include "qtutor/core/math/number.hpp"
#include "qtutor/core/model/problem.hpp"

namespace qtutor {

// One step of a worked solution: what is done (a phrase key of
// content/phrases.json, e.g. "product.cross"), the equation chain that does
// it, and the steps nested inside it (the dot and cross product of a product).
struct Step {
    std::string phrase;
    Expr math; // may be empty for a step that only says something
    std::vector<Step> substeps;
};

struct Answer {
    AnswerShape shape = AnswerShape::Scalar;
    std::vector<Number> values;
    std::vector<NumberForm> forms; // how each value is written; same size as values
    Expr display;                  // the final line, e.g. q₁q₂ = [4, 3, 4, 7]
};

// A worked solution: the problem, what was given (as math), the steps in
// order, the answer, and notes (phrase keys with optional math) such as
// "q and −q are the same rotation".
struct Solution {
    Problem problem;
    Expr given;
    std::vector<Step> steps;
    Answer answer;
    std::vector<Step> notes;
};

} // namespace qtutor
