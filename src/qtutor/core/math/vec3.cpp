#include "qtutor/core/math/vec3.hpp"

#include "qtutor/core/base/errors.hpp"

namespace qtutor {

Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
Vec3 operator*(const Number& s, const Vec3& v) { return {s * v.x, s * v.y, s * v.z}; }
Vec3 operator/(const Vec3& v, const Number& s) { return {v.x / s, v.y / s, v.z / s}; }

Number dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

Number length_squared(const Vec3& v) { return dot(v, v); }

Number length(const Vec3& v) { return length_squared(v).sqrt(); }

Vec3 normalized(const Vec3& v) {
    if (v.is_zero()) throw MathError("the zero vector has no direction");
    return v / length(v);
}

} // namespace qtutor
