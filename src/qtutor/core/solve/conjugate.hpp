#pragma once

#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/model/solution.hpp"

// Chapter section 3: the conjugate q̃ = [a, −x, −y, −z].
namespace qtutor::solvers {

// name = [a, −x, −y, −z] = [2, −3, 5, −7], with `name` the conjugate's symbol (q̃).
Step conjugate_step(const Quaternion& q, const Expr& name);

// Kind conjugate (Examples 3.1–3.3).
Solution solve_conjugate(const Quaternion& q);

} // namespace qtutor::solvers
