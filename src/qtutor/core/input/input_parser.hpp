#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/math/matrix3.hpp"
#include "qtutor/core/math/number.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/math/vec3.hpp"

namespace qtutor {

// Reading what users type: numbers, quaternions, vectors and angles in the
// chapter's notations (plain text, Unicode and simple LaTeX). Every function
// reads the whole text; anything it cannot read, and every number too large
// for exact arithmetic, throws InputError with the text and the byte position
// of the first offending character (the text's size when something is missing).
//
// Numbers are sums, differences, products and quotients of integers,
// decimals (exact: 0.25 = 1/4), square roots of rationals (sqrt(2), √2,
// \sqrt{2}) and \frac{..}{..}, with * · × ÷ and parentheses. Writing factors
// side by side multiplies them and binds tighter than * and /, so 2√3/3 is
// (2√3)/3 and 1/2√3 is 1/(2√3); a number literal never multiplies implicitly
// (2 3 is an error, not 6).

// The value of a number expression: exact whenever the text is (always, for
// now, since every notation read is exact). Throws InputError for a negative
// or non-rational radicand ("sqrt of a negative number", "nested roots are
// not supported") at the root and for division by zero at the operator.
Number parse_number(std::string_view text);

// A quaternion written [a, b, c, d], [a, (x, y, z)], [a, <x, y, z>] or
// a + bi + cj + dk (terms in any order, implicit coefficients: i - k, -j,
// √2/2 + √2/2 i). A unit repeated is an error at its second appearance.
Quaternion parse_quaternion(std::string_view text);

// A vector written (x, y, z), <x, y, z>, ⟨x, y, z⟩ or [x, y, z].
Vec3 parse_vector(std::string_view text);

// An angle: degrees unless marked otherwise (90, 90°, 90 deg, 22.5, -60);
// radians when written with π or marked rad (pi/2, 2π/3, pi/2 rad, 1.2 rad).
// Rational multiples of π and rational degrees are exact, other radians
// approximate. π marked as degrees, or π² and 1/π, are InputErrors.
Angle parse_angle(std::string_view text);

// A 3×3 matrix written by rows, [[a, b, c], [d, e, f], [g, h, i]] (rows also in
// parentheses), or with ';' between rows, [a, b, c; d, e, f; g, h, i].
Matrix3 parse_matrix(std::string_view text);

// A product of signed units, the operand of `qtutor solve units`: each factor 1, i,
// j or k (i⃗ too), with an optional sign before it (-, −, +) or in parentheses
// ((−j)), the factors side by side or separated by spaces, * or ·: "i j k",
// "-j i", "ijk", "(-k)*j". Each factor is returned as a quaternion (−j is
// [0, 0, −1, 0]). At most max_unit_factors of them.
inline constexpr std::size_t max_unit_factors = 64;
std::vector<Quaternion> parse_units(std::string_view text);

// ---- answers as students write them (read by answer_reader) ----

// The digits of a number written as one literal (12, 0.707, 65.90), sign aside.
struct LiteralDigits {
    bool decimal = false;        // written with a decimal point
    int significant_figures = 0; // digits from the first nonzero one on, trailing zeros
                                 // included (120 and 1.20 have 3); 0 for 0 and 0.00
    int decimal_places = 0;      // digits after the point: the last digit written is 10^-decimal_places
};

// How a written list is bracketed.
enum class WrittenBracket { Round, Square, Angle, Environment };

// One item of a written answer: a number or a sum a + bi + cj + dk, or a
// bracketed list of items ([1, 2, 3, 4], (x, y, z), the rows of a matrix).
struct WrittenItem {
    std::size_t begin = 0; // the bytes [begin, end) of the text it was read from
    std::size_t end = 0;
    bool is_list = false;

    // A number or a sum: the coefficients of 1, i, j, k, all times π^pi_power.
    // Exact, or decimals where a function has no exact value there (cos 22.5°).
    std::array<Number, 4> parts{};
    // The coefficients written as one number literal (0.707 in 0.707 + 0.707i), with their digits.
    std::array<std::optional<LiteralDigits>, 4> literals{};
    bool has_unit = false; // i, j or k appears
    int pi_power = 0;
    std::size_t pi_position = 0; // where π first appears
    bool arc = false;            // acos, asin or atan wrote it: an angle, not a number of radians typed

    // A list: its bracket and items. A LaTeX matrix environment of one row or one
    // column is a flat list; of several rows, a list of rows.
    WrittenBracket bracket = WrittenBracket::Square;
    std::vector<WrittenItem> items;
};

// The unit written after an answer: ° deg degrees, or rad radians.
enum class WrittenAngleUnit { None, Degrees, Radians };

// A whole written answer: one item and an optional angle unit after it.
struct WrittenAnswer {
    WrittenItem item;
    WrittenAngleUnit unit = WrittenAngleUnit::None;
    std::size_t unit_position = 0;
};

// Reads an answer of any shape, as the numbers above plus i, j, k (a + bi + cj + dk,
// any order, implicit coefficients), π (radians or the number π), the functions sqrt,
// cos, sin, tan, acos, asin, atan, e^ and exp and powers ^ (expression_parser.hpp),
// bracketed lists [..] (..) <..> ⟨..⟩, nested (200 deep at most; a '(' starts a list
// only when a comma, a ';' or space-separated numbers follow inside it), separated by
// ',', by ';' with decimal commas (0,707; 0,5), by white space (MATLAB: [1 -2 3]),
// with ';' between rows ([1 2 3; 4 5 6; 7 8 9]), LaTeX \begin{bmatrix} a & b \\ c & d
// \end{bmatrix} (also pmatrix, Bmatrix, matrix), and a trailing angle unit. It says what was written and
// leaves deciding whether that fits the expected shape to the caller. Throws
// InputError as the functions above do.
WrittenAnswer parse_written_answer(std::string_view text);

} // namespace qtutor
