#include "qtutor/core/math/trig.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "qtutor/core/base/errors.hpp"

namespace qtutor {

namespace {

// cos(15°·k) for k = 0..6; the other multiples follow by symmetry.
Exact cos_first_quadrant(int k) {
    const Exact quarter_root6 = Exact::sqrt_of(6, Rational(1, 4));
    const Exact quarter_root2 = Exact::sqrt_of(2, Rational(1, 4));
    switch (k) {
        case 0: return Exact(1);
        case 1: return quarter_root6 + quarter_root2;
        case 2: return Exact::sqrt_of(3, Rational(1, 2));
        case 3: return Exact::sqrt_of(2, Rational(1, 2));
        case 4: return Exact(Rational(1, 2));
        case 5: return quarter_root6 - quarter_root2;
        default: return Exact(0);
    }
}

// cos(15°·k) for any integer k.
Exact cos_multiple_of_15(std::int64_t k) {
    k %= 24;
    if (k < 0) k += 24;
    if (k > 12) k = 24 - k;                         // cos(360° − a) = cos a
    if (k > 6) return -cos_first_quadrant(static_cast<int>(12 - k)); // cos(180° − a) = −cos a
    return cos_first_quadrant(static_cast<int>(k));
}

} // namespace

std::optional<Exact> exact_cos(const Rational& degrees) {
    const Rational k = degrees / Rational(15);
    if (!k.is_integer()) return std::nullopt;
    // k mod 24 is all that matters; reduce before narrowing, k may be of any size.
    const std::int64_t turn = *(k.num() % Integer(24)).to_int64();
    return cos_multiple_of_15(turn);
}

std::optional<Exact> exact_sin(const Rational& degrees) { return exact_cos(Rational(90) - degrees); }

namespace {

// Beyond this many degrees an approximate angle is refused: the rounding of
// its conversion from radians (relative 1e-16) would show in the 4 decimals
// of its cosine.
constexpr double max_approximate_degrees = 1e10;

// The angle reduced to [0°, 360°) in radians, for std::cos and std::sin. An
// exact number of degrees p/q is reduced exactly (p mod 360q): 10^18° is 280°,
// not what the double 10^18·π/180 would make of it.
double reduced_radians(const Angle& angle) {
    double degrees = 0;
    if (angle.degrees.is_exact() && angle.degrees.exact().is_rational()) {
        const Rational& r = angle.degrees.exact().rational();
        const Integer turn = Integer(360) * r.den();
        Integer rest = r.num() % turn;
        if (rest.sign() < 0) rest += turn;
        degrees = static_cast<double>(ratio_to_long_double(rest, r.den()));
    } else {
        const double d = angle.degrees.to_double();
        if (!(std::fabs(d) <= max_approximate_degrees)) {
            throw OverflowError("angle too large for an accurate approximate cosine and sine (at most 10^10 degrees)");
        }
        degrees = std::fmod(d, 360.0);
    }
    return degrees * std::numbers::pi / 180.0;
}

} // namespace

Number cos_of(const Angle& angle) {
    if (angle.degrees.is_exact() && angle.degrees.exact().is_rational()) {
        if (auto c = exact_cos(angle.degrees.exact().rational())) return *c;
    }
    return Number::approximate(std::cos(reduced_radians(angle)));
}

Number sin_of(const Angle& angle) {
    if (angle.degrees.is_exact() && angle.degrees.exact().is_rational()) {
        if (auto s = exact_sin(angle.degrees.exact().rational())) return *s;
    }
    return Number::approximate(std::sin(reduced_radians(angle)));
}

std::optional<Rational> exact_acos(const Exact& x) {
    for (int k = 0; k <= 12; ++k) {
        if (cos_multiple_of_15(k) == x) return Rational(15 * k);
    }
    return std::nullopt;
}

Angle acos_of(const Number& x) {
    if (x.is_exact()) {
        if (x.exact() > Exact(1) || x.exact() < Exact(-1)) {
            throw MathError("acos is undefined outside [-1, 1]");
        }
        if (auto deg = exact_acos(x.exact())) return Angle::from_degrees(Number(*deg));
    }
    double v = x.to_double();
    constexpr double margin = 1e-9; // rounding of approximate inputs
    if (v > 1.0 + margin || v < -1.0 - margin) throw MathError("acos is undefined outside [-1, 1]");
    v = std::fmax(-1.0, std::fmin(1.0, v));
    return Angle::from_degrees(Number::approximate(std::acos(v) * 180.0 / std::numbers::pi));
}

} // namespace qtutor
