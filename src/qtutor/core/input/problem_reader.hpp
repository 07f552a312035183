#pragma once

#include <string>
#include <vector>

#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/model/problem.hpp"

namespace qtutor {

// The problem of `kind` with its operands read from the texts typed after
// `qtutor solve KIND`, in the order of the kind's usage string (rotate takes
// Q VECTOR or AXIS ANGLE VECTOR). Throws Error when the number of operands is
// wrong, and InputError (message prefixed "operand N (NAME): ", input and
// position those of that operand's text) when an operand cannot be read.
// Mathematical impossibility (a zero axis, N(q) = 0) is left to the solvers. A kind
// whose one operand is UNITS takes several words as one product (units i j k).
Problem read_problem(Kind kind, const std::vector<std::string>& operands);

} // namespace qtutor
