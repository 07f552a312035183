#pragma once

#include <vector>

#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"

// Chapter section 1: products of the units, i² = j² = k² = −1, ij = k, jk = i, ki = j
// (and, the order reversed, ji = −k, kj = −i, ik = −j).
namespace qtutor::solvers {

// Each factor is ±1, ±i, ±j or ±k as a quaternion (parse_units reads them so).
// Throws MathError for an empty product or a factor that is no signed unit.
void require_signed_units(const std::vector<Quaternion>& factors);

// The product of the factors, left to right (the plain computation).
Quaternion units_product(const std::vector<Quaternion>& factors);

// The factors as the chapter writes them: i⃗ j⃗ (−k⃗).
Expr units_expression(const std::vector<Quaternion>& factors);

// Kind units: the signs taken out in front, then one step per product, left to right.
Solution solve_units(const std::vector<Quaternion>& factors);

} // namespace qtutor::solvers
