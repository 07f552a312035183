#pragma once

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/core/math/vec3.hpp"

// Chapter section 9.b: the image u⃗' of a vector u⃗ is the vector part of q[0, u⃗]q̃.
// The rotated vector is called u⃗, as in the chapter's example, so that it never
// clashes with the axis v⃗ of the rotation quaternion's steps.
namespace qtutor::solvers {

// Kind rotate by a quaternion. A q that is not a unit quaternion is normalized
// first (its steps shown) and the rotation uses q_n: q[0, u⃗]q̃ rotates only for
// unit q, and a typed decimal quaternion is rarely exactly unit. Throws
// MathError for the zero quaternion.
Solution solve_rotate(const Quaternion& q, const Vec3& u);
// Kind rotate by an axis and an angle: the rotation quaternion's steps come
// first. Throws MathError for a zero axis.
Solution solve_rotate(const Vec3& axis, const Angle& angle, const Vec3& u);

} // namespace qtutor::solvers
