#pragma once

#include <string>

#include "qtutor/core/model/expr.hpp"
#include "qtutor/render/print/expr_printer.hpp"

namespace qtutor::detail {

// The expression as LaTeX math (amsmath), without \left \right, with
// \allowbreak after top-level relations and commas when options ask for it.
// e must not be empty.
std::string print_latex(const Expr& e, const PrintOptions& options);

} // namespace qtutor::detail
