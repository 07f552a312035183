#pragma once

#include <vector>

#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/core/solve/literals.hpp"

// Chapter section 2: the norm N(q), the length L(q) and the normalized quaternion.
namespace qtutor::solvers {

// N(name) = 1² + 0² + 2² + (−3)² = 1 + 0 + 4 + 9 = 14 (Example 2.1).
Step norm_step(const Quaternion& q, const Expr& name);
// L(name) = √N(name) = √9 = 3, or = √3 when the root does not simplify (Examples 2.2, 2.3).
Step length_step(const Quaternion& q, const Expr& name);

// The steps and the result of normalizing a quaternion.
struct Normalization {
    std::vector<Step> steps; // N, L, and result_name = q/√N(q) = q/L(q) = q/L = [...]
    Quaternion value;
    Forms forms;             // 1/√7 when L(q) is irrational (Example 2.5), else Textbook
};
// The forms of q/L(q)'s components, given L(q): 1/√7 when L(q) is irrational.
Forms normalized_forms(const Quaternion& unit, const Number& length);
// Normalizes q the way Examples 2.4 and 2.5 do, naming q `name` and the result
// `result_name`. Throws MathError for the zero quaternion.
Normalization normalization(const Quaternion& q, const Expr& name, const Expr& result_name);

// Kinds norm, length and normalize; normalize throws MathError for the zero quaternion.
Solution solve_norm(const Quaternion& q);
Solution solve_length(const Quaternion& q);
Solution solve_normalize(const Quaternion& q);

} // namespace qtutor::solvers
