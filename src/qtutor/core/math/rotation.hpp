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

} // namespace qtutor
