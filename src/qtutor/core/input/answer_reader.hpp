#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "qtutor/core/input/input_parser.hpp"
#include "qtutor/core/math/number.hpp"
#include "qtutor/core/model/solution.hpp"

namespace qtutor {

// One value of an answer and how it was written.
struct AnswerValue {
    Number value;
    // Its digits when it was written as one number literal, integer or decimal
    // (12, -0.707, 65.90; not √2/2 or 1/3): the checker's tolerance comes from them.
    std::optional<LiteralDigits> digits;
};

// An answer as a student wrote it, read into the layout AnswerShape documents
// (angles in degrees), one AnswerValue per number of the layout.
struct StudentAnswer {
    AnswerShape shape = AnswerShape::Scalar;
    std::vector<AnswerValue> values;
    // An angle written in radians (1.15 rad, π/2): values hold degrees, and a
    // literal's digits are digits of radians.
    bool radians = false;
    // A vector answer written as the pure quaternion [0, x, y, z]: values hold x, y, z.
    bool as_pure_quaternion = false;

    // The values alone, in order.
    std::vector<Number> numbers() const;
};

// The most bytes one answer may have (check --answer, a cell of grade's answers, a
// practice answer): ample for any answer, and reading costs memory in proportion.
constexpr std::size_t max_answer_length = 10'000;

// What cannot be read as an answer: a message saying what was expected and the
// byte position in the text where reading stopped.
struct InvalidAnswer {
    std::string message;
    std::size_t position = 0;
};

using ReadAnswer = std::variant<StudentAnswer, InvalidAnswer>;

// Reads a student's answer of the expected shape. What it accepts (a label
// before the last top-level '=', '≈' or ':' is skipped in each: q = ..., θ ≈ 65.9°):
//   Quaternion: [a, b, c, d], (a, b, c, d), <a, b, c, d>, [a, (x, y, z)],
//               [a, <x, y, z>], a + bi + cj + dk (any order, implicit coefficients)
//   Vector:     (x, y, z), <x, y, z>, ⟨x, y, z⟩, [x, y, z], xi + yj + zk, and the pure
//               quaternion [0, x, y, z] (as_pure_quaternion)
//   Matrix:     [[a, b, c], [d, e, f], [g, h, i]], with ( ) too, \begin{bmatrix} ... \end{bmatrix},
//               [a, b, c; d, e, f; g, h, i] and [a b c; d e f; g h i] (MATLAB)
//   Parts:      5, (3, 1, 7) | a = 5, v = (3, 1, 7) | 5 and (3, 1, 7) | [5, (3, 1, 7)] |
//               real part: 5, vector part: (3, 1, 7)
//               (';' separates too; the vector part may be 3i + j + 7k)
//   AxisAngle:  (1, 2, 2)/3, 90° | axis (1/3, 2/3, 2/3), angle 90 | v̂ = (...), θ = 90° |
//               (...) and 1.57 rad: the axis (a vector, perhaps over one divisor), then
//               a separator (',' ';' "and"), then the angle as below
//   Angle:      65.9, 65.9°, 65.9 deg, 65.9 degrees (degrees), 1.15 rad, π/2 (radians)
//   Scalar:     a number
// Numbers are those of parse_number, plus π (an approximate number outside angles) and
// the functions and powers of parse_written_answer; the components of a bracket may be
// separated by white space ([1 2 3]) or by ';' with decimal commas ([0,707; 0; 0; 0,707]).
// Anything else is an InvalidAnswer, never an error; a well-formed answer of
// another shape says what it reads as ("expected a quaternion such as [1, 2, 3, 4];
// this reads as a vector").
ReadAnswer read_answer(std::string_view text, AnswerShape expected);

// As above, but an answer that reads as one of the `also` shapes is returned with
// that shape instead of refused: the checker passes the shapes of the problem's
// common mistakes, so that a quaternion written for a dot product can be named.
ReadAnswer read_answer(std::string_view text, AnswerShape expected, std::span<const AnswerShape> also);

// "a quaternion such as [1, 2, 3, 4]", "a vector such as (1, 2, 3)", ...: the
// expected shape as the reader's messages name it.
std::string shape_description(AnswerShape shape);

} // namespace qtutor
