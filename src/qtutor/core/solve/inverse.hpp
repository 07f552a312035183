#pragma once

#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"

// Chapter section 4: the inverse q⁻¹ = q̃/N(q).
namespace qtutor::solvers {

// Kind inverse (Examples 4.1, 4.2): N(q), q̃, then q⁻¹ = q̃/N(q) = q̃/10 =
// [1/10, −2/10, −2/10, −1/10] = [1/10, −1/5, −1/5, −1/10], the unreduced
// fractions shown only when they differ from the reduced ones.
// Throws MathError for the zero quaternion.
Solution solve_inverse(const Quaternion& q);

} // namespace qtutor::solvers
