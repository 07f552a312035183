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

// How an answer key item wants its answers judged.
//
// When a student's value counts as equal to the expected value e (exact or
// approximate), in this order:
//  1. Exactly equal: a value written exactly (√2/2, 1/√2, 0.5·√2, \frac{1}{\sqrt{2}},
//     and also a literal such as 0.5 or 14) against an exact e; against an
//     approximate e, equal to 1e-9 relative.
//  2. Within absolute_tolerance of e, when the key gives one (> 0), however the
//     value was written. For angles the tolerance is in degrees.
//  3. A number literal (0.707, 65.9, 66, −0.7071; see StudentAnswer) is a rounded
//     value: it counts when it has at least significant_figures significant figures
//     and lies within half a unit of e's significant_figures-th significant figure.
//     So at 3 figures, against √2/2 = 0.707106… (a unit of 0.001) 0.707, 0.7071 and
//     0.7072 count, 0.708 does not, and 0.71 has too few figures; against 65.905…°
//     (a unit of 0.1) 65.9, 65.90 and 65.91 count, 65.8 does not, 66 has too few
//     figures. Digits beyond the required ones are not held against the student.
//     Exact e are compared exactly, and the half unit itself counts (7/8 at two
//     figures accepts 0.87 and 0.88). A zero e is matched only by rule 1. For an
//     angle written in radians (1.15 rad) the figures are those of e in radians.
// Other expressions (1.414/2, 0.7·√2) are exact values, compared by rules 1 and 2.
struct CheckPolicy {
    int significant_figures = 3;
    double absolute_tolerance = 0;
    // Accept −q for a quaternion answer, with the note "negated_rotation": q and −q
    // are the same rotation (for the kinds of NegatedAnswer::SameRotation: rotation, exp).
    bool accept_negated = false;
};

// The policy a key should use by default for a kind: 3 significant figures, no
// absolute tolerance, −q accepted for the kinds of NegatedAnswer::SameRotation.
CheckPolicy default_check_policy(Kind kind);

enum class Verdict { Correct, PartiallyCorrect, Incorrect, Invalid };

// One component of the answer and whether it is right. Names: "value" (scalar),
// "angle", "w" "x" "y" "z" (quaternion), "x" "y" "z" (vector), "R[1][1]" ..
// "R[3][3]" (matrix, row then column), "real part" "vector part x" .. "vector part z".
struct ComponentResult {
    std::string name;
    bool correct = false;
};

// The outcome of checking one answer.
struct CheckResult {
    Verdict verdict = Verdict::Invalid;
    // The weight of the right components, 0..1: each component alike, except parts,
    // where the real part is 1/2 and each vector component 1/6; 1.0 when Correct.
    double score = 0;
    std::vector<ComponentResult> components; // in the order of the answer's values
    // The key of the common mistake (content/mistakes.json) the answer is, if any.
    std::optional<std::string> mistake;
    // Note keys (content/mistakes.json): "negated_rotation", "negated_rotation_refused",
    // "given_in_radians", "too_few_significant_figures".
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

// How far from `expected` a decimal may lie and still count under rules 2 and 3
// above, for a question that can only state one interval (Moodle's numerical
// answers): the larger of the policy's absolute tolerance and half a unit of
// expected's significant_figures-th significant figure; 0 for a zero expected
// without an absolute tolerance (only 0 itself counts).
double decimal_tolerance(const Number& expected, const CheckPolicy& policy);

} // namespace qtutor
