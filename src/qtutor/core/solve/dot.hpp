#pragma once

#include <vector>

#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/core/solve/literals.hpp"

// Chapter section 5.a: the dot product, component by component.
namespace qtutor::solvers {

// One side of a dot product: its literal ([2, 1, 0, −1] or (1, 0, 1)), its
// components and the forms they are written in.
struct DotOperand {
    Expr literal;
    std::vector<Number> values;
    Forms forms;
};

struct DotWork {
    Expr math;        // lhs = A • B = (a₀)(b₀) + (a₁)(b₁) + … [= t₀ + t₁ + …] = value
    Number value;
    NumberForm form;  // 1/√6 when the products come from components written that way
};

// The chain of Example 5.a.1 for operands of equal size. With show_terms, the
// values of the nonzero products are listed before the sum when there are at
// least two of them, as Example 7.1 does.
DotWork dot_chain(const Expr& lhs, const DotOperand& a, const DotOperand& b, bool show_terms);

// The form dot_chain gives the value of a • b written in forms fa and fb.
NumberForm dot_form(const std::vector<Number>& a, const Forms& fa, const std::vector<Number>& b, const Forms& fb);

// Kind dot: q₁ • q₂ (Example 5.a.1).
Solution solve_dot(const Quaternion& q1, const Quaternion& q2);

} // namespace qtutor::solvers
