#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/math/vec3.hpp"

namespace qtutor::testing {

// Random exact inputs for property tests and cross-checks. mt19937_64's output
// is fixed by the standard, and the mapping to ranges is our own, so every
// machine draws the same inputs.
// What the components are: the textbook's mix (small integers, fractions, roots),
// three-decimal numbers as a calculator user types them (−4.567), or those and
// fractions mixed. The axis and angle of a rotation follow the style too.
enum class ComponentStyle { Textbook, Decimals, DecimalsAndFractions };

class RandomInputs {
public:
    explicit RandomInputs(std::uint64_t seed, ComponentStyle style = ComponentStyle::Textbook)
        : m_engine(seed), m_style(style) {}

    // A uniform integer in [low, high].
    std::int64_t integer(std::int64_t low, std::int64_t high) {
        const auto span = static_cast<std::uint64_t>(high - low) + 1;
        return low + static_cast<std::int64_t>(m_engine() % span);
    }

    // Mostly small integers, sometimes a fraction or a multiple of a root (Textbook).
    Number component() {
        if (m_style != ComponentStyle::Textbook) return decimal_or_fraction();
        switch (integer(0, 5)) {
            case 0: return Number(Rational(integer(-9, 9), integer(1, 6)));
            case 1: return Number(Exact::sqrt_of(integer(2, 7), Rational(integer(-3, 3), integer(1, 4))));
            default: return Number(integer(-9, 9));
        }
    }

    Quaternion quaternion() { return {component(), component(), component(), component()}; }

    Quaternion nonzero_quaternion() {
        Quaternion q = quaternion();
        while (q.is_zero()) q = quaternion();
        return q;
    }

    Vec3 vector() { return {component(), component(), component()}; }

    // A nonzero axis with small integer components (Textbook), else of the style's numbers.
    Vec3 axis() {
        Vec3 v;
        do {
            v = m_style == ComponentStyle::Textbook
                    ? Vec3{Number(integer(-4, 4)), Number(integer(-4, 4)), Number(integer(-4, 4))}
                    : Vec3{decimal_or_fraction(), decimal_or_fraction(), decimal_or_fraction()};
        } while (v.is_zero());
        return v;
    }

    // Half the time a multiple of 15° (exact), else any whole number of degrees;
    // in the decimal styles any angle to three decimals (−359.999° to 359.999°).
    Angle angle() {
        if (m_style != ComponentStyle::Textbook) return Angle::from_degrees(Number(Rational(integer(-359999, 359999), 1000)));
        if (integer(0, 1) == 0) return Angle::from_degrees(Number(15 * integer(-24, 24)));
        return Angle::from_degrees(Number(integer(-360, 360)));
    }

    // 1 to max_count factors, each ±1, ±i, ±j or ±k (1 one time in eight), as quaternions.
    std::vector<Quaternion> signed_units(int max_count) {
        std::vector<Quaternion> units(static_cast<std::size_t>(integer(1, max_count)));
        for (Quaternion& u : units) {
            const std::int64_t which = integer(0, 7) == 0 ? 0 : integer(1, 3);
            const Number sign(integer(0, 1) == 0 ? 1 : -1);
            u = {Number(which == 0 ? 1 : 0), Number(which == 1 ? 1 : 0), Number(which == 2 ? 1 : 0), Number(which == 3 ? 1 : 0)};
            u = sign * u;
        }
        return units;
    }

    // A multiple of 30°: its half is a multiple of 15°, so every rotation built from it is exact.
    Angle exact_angle() { return Angle::from_degrees(Number(30 * integer(-12, 12))); }

private:
    // −9.999 to 9.999 in steps of 0.001; in the mixed style, a fraction a/b (b ≤ 12) half the time.
    Number decimal_or_fraction() {
        if (m_style == ComponentStyle::DecimalsAndFractions && integer(0, 1) == 0) {
            return Number(Rational(integer(-9, 9), integer(1, 12)));
        }
        return Number(Rational(integer(-9999, 9999), 1000));
    }

    std::mt19937_64 m_engine;
    ComponentStyle m_style;
};

} // namespace qtutor::testing
