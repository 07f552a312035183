#pragma once

#include <array>

#include "qtutor/core/math/number.hpp"
#include "qtutor/core/math/vec3.hpp"

namespace qtutor {

// q = [w, x, y, z] = w + x i + y j + z k, scalar first (DESIGN.md).
struct Quaternion {
    Number w, x, y, z;

    static Quaternion from_parts(const Number& real, const Vec3& v) { return {real, v.x, v.y, v.z}; }
    // The pure quaternion [0, v] of a vector (chapter section 9).
    static Quaternion pure(const Vec3& v) { return from_parts(Number(0), v); }

    Vec3 vector() const { return {x, y, z}; }
    std::array<Number, 4> components() const { return {w, x, y, z}; }
    bool is_zero() const { return w.is_zero() && x.is_zero() && y.is_zero() && z.is_zero(); }

    friend bool operator==(const Quaternion&, const Quaternion&) = default;
};

Quaternion operator+(const Quaternion& a, const Quaternion& b);
Quaternion operator-(const Quaternion& a, const Quaternion& b);
Quaternion operator-(const Quaternion& a);
Quaternion operator*(const Number& s, const Quaternion& q);
// q/s; throws MathError when s is zero.
Quaternion operator/(const Quaternion& q, const Number& s);
// Hamilton product: i j = k, j k = i, k i = j, i j k = −1.
Quaternion operator*(const Quaternion& a, const Quaternion& b);

// q̃ = [w, −x, −y, −z].
Quaternion conjugate(const Quaternion& q);
// The chapter's norm N(q) = w² + x² + y² + z² (the square of the length).
Number norm_squared(const Quaternion& q);
// The chapter's length L(q) = √N(q).
Number length(const Quaternion& q);
// q₁ • q₂ = w₁w₂ + x₁x₂ + y₁y₂ + z₁z₂.
Number dot(const Quaternion& a, const Quaternion& b);
// q⁻¹ = q̃/N(q); throws MathError for the zero quaternion.
Quaternion inverse(const Quaternion& q);
// q/L(q); throws MathError for the zero quaternion.
Quaternion normalized(const Quaternion& q);

} // namespace qtutor
