#pragma once

// The sizes of the text fields qtutor takes in, one rule at every door: the
// roster reader, sheet's options and the answer key reader refuse the same
// texts, so a sheet that is written is a key that reads back (doc/LIMITS.md).

#include <cstddef>

namespace qtutor {

constexpr std::size_t max_id_length = 200;       // a student's id, an item's id
constexpr std::size_t max_name_length = 1000;    // a student's name; a sheet's title, school, course and date
constexpr std::size_t max_operand_length = 500;  // an operand or exact answer stored in a key

// The checking rules a key may carry, and --significant-figures and --angle-tolerance may set.
constexpr int max_significant_figures = 17;          // a double's digits
constexpr double max_angle_tolerance_degrees = 5.0;  // beyond that, angle.doubled and others blur

} // namespace qtutor
