#include "qtutor/core/math/angle.hpp"

#include <numbers>

namespace qtutor {

Angle Angle::from_radians(double radians) {
    if (radians == 0.0) return Angle{Number(0)};
    return Angle{Number::approximate(radians * 180.0 / std::numbers::pi)};
}

double Angle::radians() const { return degrees.to_double() * std::numbers::pi / 180.0; }

} // namespace qtutor
