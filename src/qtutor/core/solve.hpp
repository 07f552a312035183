#pragma once

#include "qtutor/core/problem.hpp"
#include "qtutor/core/solution.hpp"

namespace qtutor {

// Solves the problem step by step, the way the chapter does. Throws MathError
// for impossible problems (inverse of zero, zero axis, missing operands) and
// OverflowError when exact numbers grow too large.
Solution solve(const Problem& problem);

} // namespace qtutor
