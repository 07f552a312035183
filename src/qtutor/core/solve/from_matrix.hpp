#pragma once

#include "qtutor/core/math/matrix3.hpp"
#include "qtutor/core/model/solution.hpp"

// Section 10 backwards: the quaternion of a rotation matrix by the trace method
// (Shepperd's). From section 10's matrix, 1 + R₁₁ + R₂₂ + R₃₃ = 4w², 1 + R₁₁ − R₂₂ − R₃₃ =
// 4x² (and so on), R₃₂ − R₂₃ = 4wx, R₁₃ − R₃₁ = 4wy, R₂₁ − R₁₂ = 4wz, R₁₂ + R₂₁ = 4xy,
// R₁₃ + R₃₁ = 4xz, R₂₃ + R₃₂ = 4yz: one component from a root, the largest (the branch of
// the largest of tr R, R₁₁, R₂₂, R₃₃), the other three by dividing by 4 times it.
namespace qtutor::solvers {

// Throws MathError, one line, unless RᵀR = I and det R = 1 (exactly, for exact entries).
void require_rotation_matrix(const Matrix3& r);

// Kind from-matrix: the check that R is a rotation, the trace and the diagonal, the
// branch, its root, the three divisions, and the sign chosen so that w ≥ 0 (for w = 0,
// the first nonzero component positive). Throws as require_rotation_matrix.
Solution solve_from_matrix(const Matrix3& r);

} // namespace qtutor::solvers
