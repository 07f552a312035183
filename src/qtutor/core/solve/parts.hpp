#pragma once

#include "qtutor/core/math/number.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/core/math/vec3.hpp"

// Chapter sections 1 and 9.a: a quaternion's real and vector part, and back.
namespace qtutor::solvers {

// Kind parts: a = 5 and v⃗ = (3, 1, 7) of q = [5, 3, 1, 7] (Example 1.1).
Solution solve_parts(const Quaternion& q);
// Kind from-parts: q = [5, 2, 6, −4] = 5 + 2i⃗ + 6j⃗ − 4k⃗ = 5 + v⃗ = [5, v⃗] (Examples 1.2, 1.3).
Solution solve_from_parts(const Number& real, const Vec3& v);
// Kind vector: q_v = [0, v⃗] = [0, 1, 3, −5] (Examples 9a.1, 9a.2).
Solution solve_vector(const Vec3& v);

} // namespace qtutor::solvers
