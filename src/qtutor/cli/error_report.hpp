#pragma once

#include <ostream>
#include <string_view>

#include "qtutor/core/base/errors.hpp"

namespace qtutor::cli {

// Writes "qtutor: error: MESSAGE" as one line.
void report_error(std::ostream& out, std::string_view message);

// Writes the error line, then the input with a caret under the position.
void report_input_error(std::ostream& out, const InputError& error);

} // namespace qtutor::cli
