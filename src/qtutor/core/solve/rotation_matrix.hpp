#pragma once

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/core/math/vec3.hpp"

// Chapter sections 10 and 6: the rotation matrix of a quaternion, and the same
// matrix from an axis and an angle by Rodrigues' formula.
namespace qtutor::solvers {

// Kind matrix: section 10's formula, substituted, and the result. The formula
// is a rotation matrix only for a unit q, so a q that is not a unit quaternion
// is normalized first (its steps shown, and a note says so); the matrix then
// rotates exactly as `rotate` does with the same q. Throws MathError for the
// zero quaternion.
Solution solve_matrix(const Quaternion& q);

// Kind rodrigues: v̂, Skew(v̂), Skew²(v̂), sin θ and 1 − cos θ, and
// R = I + sin θ·Skew(v̂) + (1 − cos θ)·Skew²(v̂). Throws MathError for a zero axis.
Solution solve_rodrigues(const Vec3& axis, const Angle& angle);

} // namespace qtutor::solvers
