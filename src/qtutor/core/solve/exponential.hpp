#pragma once

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/core/math/vec3.hpp"

// Chapter section 8: a rotation quaternion as the exponential e^{(θ/2)v̂}, angle in radians.
namespace qtutor::solvers {

// An angle in radians as a multiple of π (π/2, 5π/18) when its degrees are
// rational, else as a decimal number of radians.
Expr radians_of(const Angle& angle);

// Kind exp (Example 8.1): θ/2, v̂, θ in radians, q = cos(θ/2) + v̂ sin(θ/2),
// q = e^{(θ/2)v̂} = e^{(π/4)v̂} and the quaternion it stands for. Throws MathError for a zero axis.
Solution solve_exp(const Vec3& axis, const Angle& angle);

} // namespace qtutor::solvers
