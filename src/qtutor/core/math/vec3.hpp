#pragma once

#include <array>

#include "qtutor/core/math/number.hpp"

namespace qtutor {

// A 3-vector (x, y, z) over qtutor's numbers.
struct Vec3 {
    Number x, y, z;

    std::array<Number, 3> components() const { return {x, y, z}; }
    bool is_zero() const { return x.is_zero() && y.is_zero() && z.is_zero(); }

    friend bool operator==(const Vec3&, const Vec3&) = default;
};

Vec3 operator+(const Vec3& a, const Vec3& b);
Vec3 operator-(const Vec3& a, const Vec3& b);
Vec3 operator-(const Vec3& a);
Vec3 operator*(const Number& s, const Vec3& v);
// v/s; throws MathError when s is zero.
Vec3 operator/(const Vec3& v, const Number& s);

Number dot(const Vec3& a, const Vec3& b);
Vec3 cross(const Vec3& a, const Vec3& b);
// ‖v‖² = x² + y² + z².
Number length_squared(const Vec3& v);
// ‖v‖: exact when ‖v‖² is rational.
Number length(const Vec3& v);
// v/‖v‖; throws MathError for the zero vector.
Vec3 normalized(const Vec3& v);

} // namespace qtutor
