#pragma once

#include <optional>

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/math/exact.hpp"

namespace qtutor {

// cos and sin of an exact number of degrees, when it is a multiple of 15°
// (cos 15° = (√6 + √2)/4, ...); nothing otherwise.
std::optional<Exact> exact_cos(const Rational& degrees);
std::optional<Exact> exact_sin(const Rational& degrees);

// cos and sin of any angle: exact where exact_cos/exact_sin know it, else approximate.
Number cos_of(const Angle& angle);
Number sin_of(const Angle& angle);

// The angle in [0°, 180°] whose cosine is x, recognized exactly for the
// cosines of multiples of 15° (±1, ±1/2, ±√2/2, ±√3/2, ±(√6 ± √2)/4, 0).
std::optional<Rational> exact_acos(const Exact& x);

// acos in degrees: exact where exact_acos knows it, else approximate.
// Throws MathError when |x| > 1 (beyond a rounding margin for approximations).
Angle acos_of(const Number& x);

} // namespace qtutor
