#include "qtutor/core/math/quaternion.hpp"

#include "qtutor/core/base/errors.hpp"

namespace qtutor {

Quaternion operator+(const Quaternion& a, const Quaternion& b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
Quaternion operator-(const Quaternion& a, const Quaternion& b) { return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}; }
Quaternion operator-(const Quaternion& a) { return {-a.w, -a.x, -a.y, -a.z}; }
Quaternion operator*(const Number& s, const Quaternion& q) { return {s * q.w, s * q.x, s * q.y, s * q.z}; }
Quaternion operator/(const Quaternion& q, const Number& s) { return {q.w / s, q.x / s, q.y / s, q.z / s}; }

Quaternion operator*(const Quaternion& a, const Quaternion& b) {
    // [a₁a₂ − v₁•v₂, a₁v₂ + a₂v₁ + v₁×v₂], the chapter's formula (section 5.c).
    const Vec3 v1 = a.vector();
    const Vec3 v2 = b.vector();
    return Quaternion::from_parts(a.w * b.w - dot(v1, v2), a.w * v2 + b.w * v1 + cross(v1, v2));
}

Quaternion conjugate(const Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }

Number norm_squared(const Quaternion& q) { return dot(q, q); }

Number length(const Quaternion& q) { return norm_squared(q).sqrt(); }

Number dot(const Quaternion& a, const Quaternion& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

Quaternion inverse(const Quaternion& q) {
    if (q.is_zero()) throw MathError("the zero quaternion has no inverse (N(q) = 0)");
    return conjugate(q) / norm_squared(q);
}

Quaternion normalized(const Quaternion& q) {
    if (q.is_zero()) throw MathError("the zero quaternion cannot be normalized (L(q) = 0)");
    return q / length(q);
}

} // namespace qtutor
