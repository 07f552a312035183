#pragma once

#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"

// Section 6 backwards: the axis and angle of the rotation a quaternion performs.
// From q = [cos(θ/2), v̂ sin(θ/2)]: θ = 2·acos(w), sin(θ/2) = √(1 − w²) = L(v⃗), v̂ = v⃗/sin(θ/2).
namespace qtutor::solvers {

// Kind axis-angle: q normalized first when N(q) ≠ 1 (N, L, q/L shown), −q taken when
// w < 0 (the same rotation, so that θ is in [0°, 180°]), θ, sin(θ/2) and v̂. Throws
// MathError for the zero quaternion and for θ = 0 (no axis), as rotation_axis_angle.
Solution solve_axis_angle(const Quaternion& q);

} // namespace qtutor::solvers
