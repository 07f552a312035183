#pragma once

#include <string_view>

#include "qtutor/core/angle.hpp"
#include "qtutor/core/number.hpp"
#include "qtutor/core/quaternion.hpp"
#include "qtutor/core/vec3.hpp"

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

} // namespace qtutor
