#pragma once

#include <vector>

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/core/solve/literals.hpp"
#include "qtutor/core/math/vec3.hpp"

// Chapter section 6: the rotation quaternion q = [cos(θ/2), v̂ sin(θ/2)] of an axis and an angle.
namespace qtutor::solvers {

// The normalized axis and the step that gets it.
struct AxisWork {
    Step step;     // v̂ = v⃗/‖v⃗‖ = (1,0,1)/√2 = (1/√2, 0, 1/√2), ‖v⃗‖ as a substep; or v̂ = v⃗ when ‖v⃗‖ = 1
    Vec3 unit;
    Forms forms;   // 1/√2 when ‖v⃗‖ is irrational
    Expr literal;  // (1/√2, 0, 1/√2)
};
// Normalizes a rotation axis (Examples 6.1–6.3). Throws MathError for the zero vector.
AxisWork axis_normalization(const Vec3& axis);

// θ/2 = 90°/2 = 45°.
Step half_angle_step(const Angle& angle);
// cos(θ/2) and sin(θ/2) of the angle θ: exact for multiples of 15°, else ≈.
Step half_angle_trig_step(const Angle& angle);
// q = [cos(45°), v̂ sin(45°)] = [√2/2, (√2/2)(1/√2, 0, 1/√2)] = [√2/2, 1/2, 0, 1/2].
Step assemble_step(const Angle& angle, const AxisWork& axis);

// The steps of Examples 6.1–6.3 and the rotation quaternion.
struct RotationWork {
    std::vector<Step> steps; // formula, axis, half angle, its cos and sin, assembly
    Quaternion value;
};
// Throws MathError for a zero axis.
RotationWork rotation_steps(const Vec3& axis, const Angle& angle);

// Kind rotation. Throws MathError for a zero axis.
Solution solve_rotation(const Vec3& axis, const Angle& angle);

} // namespace qtutor::solvers
