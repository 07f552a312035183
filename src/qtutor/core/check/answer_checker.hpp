#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "qtutor/core/input/answer_reader.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/math/number.hpp"
#include "qtutor/core/model/problem.hpp"
#include "qtutor/core/model/solution.hpp"

namespace qtutor {

// How an answer key item wants its answers judged: a tolerance a teacher can state.
//
// A student's value counts as equal to the expected value e (exact or approximate)
// when, in this order:
//  1. It is exactly equal: a value written exactly (√2/2, 1/√2, 0.5·√2,
//     \frac{1}{\sqrt{2}}, and also a literal such as 0.5 or 14) against an exact e;
//     against an approximate e, equal to 1e-9 relative.
//  2. It lies within absolute_tolerance of e, when the key gives one (> 0).
//  3. It lies within the answer's tolerance, however it was written:
//     - an angle: within angle_degrees of e (±0.1° by default), at 19° as at 127°;
//     - a quaternion, vector, matrix or parts: within half a unit of the
//       significant_figures-th significant figure of the expected answer's largest
//       component, the same for every component, so the answer is judged relative to
//       its size: next to 6.352 (a unit of 0.01) 0.0097 and 0.01 count for 0.00966;
//     - a scalar (norm, length, dot): within half a unit of e's own
//       significant_figures-th significant figure (at 3 figures, 0.707 and 0.7072 for
//       √2/2, not 0.708).
//     Exact values are compared exactly, and the half unit itself counts (7/8 at two
//     figures accepts 0.87 and 0.88). A zero scalar, or an answer whose components are
//     all zero, is matched only by rules 1 and 2.
// A value that does not count gets the note "too_few_significant_figures" only when it
// is a decimal fraction (0.71) that is e rounded at its own last digit: an integer
// (3, 66) or an expression (1.414/2) is an exact claim, and is simply wrong.
struct CheckPolicy {
    int significant_figures = 3;
    double angle_degrees = 0.1;
    double absolute_tolerance = 0;
    // Accept −q for a quaternion answer, with the note "negated_rotation": q and −q
    // are the same rotation (for the kinds of NegatedAnswer::SameRotation: rotation, exp).
    bool accept_negated = false;
};

// The policy a key should use by default for a kind: 3 significant figures, ±0.1°,
// no absolute tolerance, −q accepted for the kinds of NegatedAnswer::SameRotation.
CheckPolicy default_check_policy(Kind kind);

enum class Verdict { Correct, PartiallyCorrect, Incorrect, Invalid };

// One component of the answer, whether it is right, and whether it earns its share
// of the score. Names: "value" (scalar), "angle", "w" "x" "y" "z" (quaternion), "x"
// "y" "z" (vector), "R[1][1]" .. "R[3][3]" (matrix, row then column), "real part"
// "vector part x" .. "vector part z", "axis x" .. "axis z" "angle" (axis-angle).
struct ComponentResult {
    std::string name;
    bool correct = false;
    // False for a right component that earns nothing: one a named mistake's rule
    // gets right too, or a zero matching a zero when no nonzero component is right
    // (the notes "mistake_no_credit" and "zeros_only" say so).
    bool credited = false;
};

// The outcome of checking one answer.
struct CheckResult {
    Verdict verdict = Verdict::Invalid;
    // The weight of the right components, 0..1: each component alike, except parts,
    // where the real part is 1/2 and each vector component 1/6 (axis-angle: the angle 1/2,
    // each axis component 1/6); 1.0 when Correct.
    double score = 0;
    std::vector<ComponentResult> components; // in the order of the answer's values
    // The key of the common mistake (content/mistakes.json) the answer is, if any.
    std::optional<std::string> mistake;
    // Note keys (content/mistakes.json): "negated_rotation", "negated_rotation_refused",
    // "given_in_radians", "vector_as_pure_quaternion", "too_few_significant_figures", "zeros_only",
    // "mistake_no_credit", "axis_not_unit" (an axis-angle answer's axis the right way but
    // not of length 1: only the angle credited), "negated_axis_half_turn" (−v̂ at 180°, right).
    std::vector<std::string> notes;
    // How the answer was read (its shape may be a mistake's: a quaternion for a dot
    // product); empty for Invalid.
    std::optional<StudentAnswer> read;
    // For Invalid: what cannot be read, and the byte position in the text.
    std::string message;
    std::size_t position = 0;
};

// Checks a student's answer text to the problem against the expected answer (the
// solver's): reads it (Invalid, never Incorrect, when it cannot be read or has
// another shape), compares component by component under the policy, and names the
// common mistake (mistakes.hpp) the answer matches under the same rules. A
// quaternion written for a scalar is read only to name a mistake (dot.as_product),
// and Invalid otherwise. Never throws for anything the student writes; throws
// std::invalid_argument when `expected` has the wrong number of values for its shape.
CheckResult check_answer(const Problem& problem, const Answer& expected, std::string_view student_text,
                         const CheckPolicy& policy);

// The same check against a solution of solve(): its problem and answer, with the
// common mistakes computed from that answer instead of solving the problem again
// (graders check many answers). Throws as above.
CheckResult check_answer(const Solution& solution, std::string_view student_text, const CheckPolicy& policy);

// Every note key check_answer can give.
std::span<const std::string_view> all_note_keys();

// How far from its expected value any component of an answer of `shape` with the
// expected `values` may lie and still count under rules 2 and 3 above, for a question
// that can only state one interval per value (Moodle's numerical answers and gaps):
// the larger of the policy's absolute tolerance and rule 3's; 0 for a zero scalar or
// an all-zero answer without an absolute tolerance (only 0 itself counts).
double decimal_tolerance(AnswerShape shape, std::span<const Number> values, const CheckPolicy& policy);

} // namespace qtutor
