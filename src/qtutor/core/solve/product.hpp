#pragma once

#include <vector>

#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/core/math/vec3.hpp"

// Chapter section 5.c: the product q₁q₂ = [a₁a₂ − v⃗₁•v⃗₂, a₁v⃗₂ + a₂v⃗₁ + v⃗₁×v⃗₂].
namespace qtutor::solvers {

// v⃗₁ × v⃗₂ = |i⃗ j⃗ k⃗; x₁ y₁ z₁; x₂ y₂ z₂| = |y₁ z₁; y₂ z₂| i⃗ − … = (0 − 2)i⃗ − (1 − 1)j⃗
// + (2 − 0)k⃗ = −2i⃗ + 2k⃗ = (−2, 0, 2): the cofactor expansion of Example 5.c.1.
Step cross_step(const Vec3& v1, const Vec3& v2, const Expr& name1, const Expr& name2);

// The steps of a product and its value.
struct ProductWork {
    std::vector<Step> steps; // formula, parts, substitution (with scaling, dot and cross as substeps), result
    Quaternion value;
};
// Multiplies a by b the way Examples 5.c.1 and 5.c.2 do; `lhs` names the product (q₁q₂, q[0, u⃗]).
ProductWork product_steps(const Quaternion& a, const Quaternion& b, const Expr& lhs);

// Kind product: q₁q₂.
Solution solve_product(const Quaternion& q1, const Quaternion& q2);

} // namespace qtutor::solvers
