#pragma once

#include "qtutor/core/math/number.hpp"

namespace qtutor {

// An angle, kept in degrees as the chapter does: exact when it is a rational
// number of degrees (90, 22.5, π/4 rad = 45), approximate otherwise (1.2 rad).
struct Angle {
    Number degrees;

    static Angle from_degrees(Number deg) { return Angle{std::move(deg)}; }
    // r·π radians with rational r: exact, 180·r degrees.
    static Angle from_pi_radians(const Rational& multiple_of_pi) { return Angle{Number(multiple_of_pi * Rational(180))}; }
    // A plain number of radians: approximate unless it is zero.
    static Angle from_radians(double radians);

    Angle half() const { return Angle{degrees / Number(2)}; }
    // The angle in radians as a multiple of π: exact when degrees are exact.
    Number radians_over_pi() const { return degrees / Number(180); }
    double radians() const;
};

} // namespace qtutor
