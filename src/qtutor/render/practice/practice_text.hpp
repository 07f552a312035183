#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/core/practice/practice_session.hpp"

namespace qtutor {

// What `qtutor practice` prints, as pure functions of the session's data.
// Words wrap at 80 columns; math lines are never broken (as render_text does).

// The first lines: how many exercises, from which sections, the difficulty and
// the seed (to replay the session), and how to answer.
std::string practice_welcome(const PracticeOptions& options, const GeneratorSpec& spec);

// The commands the prompt knows and the notations answers may use.
std::string practice_help();

// The exercise's header ("Exercise 2 of 5 · Product of two quaternions (5.c)",
// "again, with new numbers" for one that came back) and its prompt with Unicode
// math, wrapped without breaking inside brackets. `total` is the number of
// exercises shown so far and still to come.
std::string practice_exercise(const PracticeItem& item, std::size_t total);

// The reply to a graded answer: the check report (render_check_text: how it was
// read, the verdict, the components with ✓/✗, the named mistake and notes),
// then for a correct answer the short solution, else what to do next.
std::string practice_verdict(const PracticeItem& item, const CheckResult& result);

// The reply to an answer that cannot be read: why, the answer with a caret at
// the place, and that it does not count.
std::string practice_unreadable(std::string_view text, const CheckResult& result);

// Hint `step` (1-based) of the item: "Hint 2 of 7:" and exactly the lines
// `qtutor solve` prints for that step (render_text_steps). Throws
// std::out_of_range for a step the solution does not have.
std::string practice_hint(const PracticeItem& item, std::size_t step);

// The reply to `hint` when every step is shown already.
std::string practice_no_more_hints(const PracticeItem& item);

// The whole worked solution, as `qtutor solve` prints it (render_text).
std::string practice_steps(const PracticeItem& item);

// The short solution after a right answer: the top-level steps (without the
// nested ones) and the answer.
std::string practice_short_solution(const PracticeItem& item);

// The reply to `skip`: the answer, so that the student sees it.
std::string practice_skipped(const PracticeItem& item);

// That the item's kind comes back later with new numbers.
std::string practice_comes_back(const PracticeItem& item);

// The end: score, hints used, the mistakes made (by name, with counts) and the
// sections to review with their rules. Throws std::logic_error for a mistake key
// content/mistakes.json lacks.
std::string practice_summary(const PracticeSummary& summary, const GeneratorSpec& spec);

} // namespace qtutor
