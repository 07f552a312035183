#pragma once

#include "qtutor/core/math/number.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"

// Chapter section 5.b: sums and linear combinations of quaternions.
namespace qtutor::solvers {

// Kind add: q₁ + q₂ = [2,1,0,−1] + [3,1,−2,1] = [2 + 3, …] = [5, 2, −2, 0] (Example 5.b.1).
Solution solve_add(const Quaternion& q1, const Quaternion& q2);
// Kind combine: 3q₁ − 2q₂ = 3[2,1,0,−1] − 2[3,1,−2,1] = [6,3,0,−3] − [6,2,−4,2]
// = [0, 1, 4, −5] (Example 5.b.2); a negative scalar is written as subtraction.
Solution solve_combine(const Number& a, const Quaternion& q1, const Number& b, const Quaternion& q2);

} // namespace qtutor::solvers
