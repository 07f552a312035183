#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/model/expr.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/render/print/expr_printer.hpp"

namespace qtutor {

// The verdict as people read it: "correct", "partially correct", "incorrect", "invalid".
std::string_view verdict_name(Verdict verdict);

// The verdict as JSON writes it: "correct", "partially_correct", "incorrect", "invalid".
std::string_view verdict_key(Verdict verdict);

// The score as a fraction of the components: "1/4", "4/4", and in sixths for parts
// (the real part weighs 3/6): "5/6".
std::string score_fraction(const CheckResult& result);

// A score (or points) as a decimal with at most two places: "0.25", "1", "0.83".
std::string score_decimal(double score);

// How the answer was read, labelled as the expected answer is ("q₁q₂ = [4, 7, 4, 3]",
// "a = 5, v⃗ = (3, 1, 7)"; unlabelled when it has another shape), decimal literals
// with the digits written. Throws std::logic_error for a result without a reading.
Expr read_expression(const StudentAnswer& read, const Answer& expected);

// How the answer was read, as JSON: {shape, text, ascii, value}, text and ascii
// being read_expression printed (the "read" member of check_result_json).
nlohmann::json read_json(const StudentAnswer& read, const Answer& expected, const PrintOptions& options = {});

// The result for the terminal: "Read as: …", "Verdict: …", "Score: 1/4 (0.25)",
// the components with ✓/✗, the named mistake and the notes with their feedback
// (wrapped at 80 columns), and with show_steps the worked solution (render_text).
// An Invalid result gives its message. Throws std::logic_error for a mistake or
// note key content/mistakes.json lacks.
std::string render_check_text(const CheckResult& result, const Solution& solution, bool show_steps,
                              const PrintOptions& options = {});

// The result as JSON: verdict, score, components [{name, correct}], mistake
// {key, name, feedback} or null, notes [{key, name, feedback}], read {text, ascii,
// value} (null for Invalid), message and position (Invalid only), and with
// show_steps "solution" (solution_json). Throws like render_check_text.
nlohmann::json check_result_json(const CheckResult& result, const Solution& solution, bool show_steps,
                                 const PrintOptions& options = {});

// One line of feedback for a grade book: the mistake's name and feedback, the
// wrong components, the notes' feedback, or the reader's message for Invalid.
// Empty for a plain correct answer. Throws like render_check_text.
std::string feedback_line(const CheckResult& result);

} // namespace qtutor
