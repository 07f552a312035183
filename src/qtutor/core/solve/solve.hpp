#pragma once

#include "qtutor/core/model/problem.hpp"
#include "qtutor/core/model/solution.hpp"

namespace qtutor {

// Solves the problem step by step, the way the chapter does. Throws MathError
// for impossible problems (inverse of zero, zero axis, missing operands) and
// OverflowError when exact numbers grow too large.
Solution solve(const Problem& problem);

// The answer alone, for graders and for verifying keys: the shape, values and
// forms solve(problem).answer has, computed without recording any step (its
// display is empty). Throws as solve() does.
Answer solve_answer(const Problem& problem);

} // namespace qtutor
