#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "qtutor/core/practice/practice_session.hpp"

namespace qtutor {

// The version of the practice log's layout.
inline constexpr int practice_log_version = 1;

// "finished", "quit", "end_of_input" or "interrupted".
std::string_view practice_end_key(PracticeEnd end);

// A whole practice session as JSON: schema, version, generator, the options
// (seed as a string: 64-bit seeds do not fit a reader's doubles), how it ended,
// each exercise (number, its own seed, repeat_of, outcome, hints, steps_shown,
// the answer key item answer_key_item writes, and the events in order: answers
// with what was typed and check_result_json's verdict, hints with the step
// revealed, steps, skip) and the summary. No clock and no paths: the same seed
// and the same answers give the same log. Throws std::logic_error like answer_key_item.
nlohmann::json practice_log_json(const PracticeSession& session);

// practice_log_json as text, indented by two, ending with a newline; bytes of
// what the student typed that are not UTF-8 are replaced, never fatal.
std::string practice_log_text(const PracticeSession& session);

} // namespace qtutor
