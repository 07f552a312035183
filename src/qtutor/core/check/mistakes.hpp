#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "qtutor/core/math/number.hpp"
#include "qtutor/core/model/problem.hpp"
#include "qtutor/core/model/solution.hpp"

namespace qtutor {

// A wrong answer that a common mistake gives: the mistake's key (a key of
// content/mistakes.json, e.g. "product.order"), and the answer's shape and values
// laid out as AnswerShape documents (angles in degrees). Values may be approximate.
struct Mistake {
    std::string key;
    AnswerShape shape = AnswerShape::Scalar;
    std::vector<Number> values;
};

// The answers the common mistakes of the problem's kind give, each computed by the
// chapter's mathematics with one rule changed (q₂q₁ for q₁q₂, θ for θ/2, q/N(q) for
// q̃/N(q), ...), in a fixed order per kind. A mistake that gives the right answer
// (for rotations: ± the right answer), or the answer of a mistake before it, is left
// out, since it cannot be told apart; so is one whose computation fails (acos of a
// number outside [−1, 1], exact numbers too large). Throws MathError or
// OverflowError only when the problem itself cannot be solved.
std::vector<Mistake> common_mistakes(const Problem& problem);

// As above, for a problem already solved: `right` is solve(problem).answer, which
// is then not computed again. Throws MathError or OverflowError as above.
std::vector<Mistake> common_mistakes(const Problem& problem, const Answer& right);

// Every key common_mistakes can return, for every kind.
std::span<const std::string_view> all_mistake_keys();

} // namespace qtutor
