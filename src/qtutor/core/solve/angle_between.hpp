#pragma once

#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"

// Chapter section 7: the angle between two normalized quaternions, θ = cos⁻¹(q₁ • q₂).
namespace qtutor::solvers {

// Kind angle (Examples 7.1–7.3). A quaternion that is not a unit quaternion is
// normalized first, with its steps shown. Notes say that q and −q are the same
// rotation and how far the rotation from one orientation to the other turns.
// Throws MathError when either quaternion is zero.
Solution solve_angle(const Quaternion& q1, const Quaternion& q2);

} // namespace qtutor::solvers
