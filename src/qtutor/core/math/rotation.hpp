#pragma once

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/math/matrix3.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/math/vec3.hpp"

namespace qtutor {

// The plain computations of chapter sections 6, 9.b and 10, without steps:
// the solvers record how they get there, property tests compare against these.

// q = [cos(θ/2), v̂ sin(θ/2)]; throws MathError for a zero axis.
Quaternion rotation_quaternion(const Vec3& axis, const Angle& angle);
// The vector part of q [0, v] q̃ (active rotation).
Vec3 rotate(const Quaternion& q, const Vec3& v);
// Section 10's matrix of q (meant for unit q).
Matrix3 rotation_matrix(const Quaternion& q);
// R = I + sin θ·Skew(v̂) + (1 − cos θ)·Skew²(v̂); throws MathError for a zero axis.
Matrix3 rodrigues_matrix(const Vec3& axis, const Angle& angle);

// Whether m is a rotation matrix: mᵀm = I and det m = 1 (exact comparisons for exact entries).
bool is_rotation_matrix(const Matrix3& m);
// Shepperd's trace method (from-matrix): which of tr R, R₁₁, R₂₂, R₃₃ is the largest,
// 0 to 3 (the first of equals), so that the root taken is at least 1/2 and the divisions safe.
int shepperd_branch(const Matrix3& r);
// q of a rotation matrix by the branch: the branch's component ½√(1 + …) first, the
// others divided by 4 times it; that component positive, w of either sign.
Quaternion shepperd_quaternion(const Matrix3& r, int branch);
// q or −q: the one with w > 0, or for w = 0 the one whose first nonzero component is positive.
Quaternion with_positive_sign(const Quaternion& q);
// The quaternion of a rotation matrix with w ≥ 0 (shepperd_quaternion with_positive_sign);
// rotation_matrix of it is r. Meant for rotation matrices.
Quaternion quaternion_of_matrix(const Matrix3& r);
// The axis and angle of the rotation q performs (kind axis-angle, section 6 backwards):
// q normalized when N(q) ≠ 1, −q taken when w < 0, then θ = 2·acos(w) in [0°, 180°],
// exact where acos is known (trig.hpp), and v̂ = v⃗/sin(θ/2) with sin(θ/2) = √(1 − w²).
// Throws MathError for the zero quaternion and for θ = 0 (q = ±[1, 0, 0, 0]: no turn,
// so no axis).
struct AxisAndAngle {
    Vec3 axis;
    Angle angle;
};
AxisAndAngle rotation_axis_angle(const Quaternion& q);

// √x exactly where Exact can write it (a rational, or a nested root that denests), else approximate.
Number exact_or_approximate_sqrt(const Number& x);

} // namespace qtutor
