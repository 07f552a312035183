#pragma once

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/math/vec3.hpp"
#include "qtutor/core/model/solution.hpp"

// Two rotations in turn (sections 6 and 5.c): first θ₁ about v⃗₁, then θ₂ about v⃗₂, is
// the rotation q = q₂q₁: the quaternion of the turn made first stands on the right,
// next to the vector it turns, q₂(q₁[0, u⃗]q̃₁)q̃₂ = (q₂q₁)[0, u⃗](q₂q₁)~.
namespace qtutor::solvers {

// Kind compose: q₁ and q₂ as section 6 builds them, then their product as section 5.c
// multiplies. Throws MathError for a zero axis.
Solution solve_compose(const Vec3& axis1, const Angle& angle1, const Vec3& axis2, const Angle& angle2);

} // namespace qtutor::solvers
