#include "qtutor/core/math/rotation.hpp"

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/math/trig.hpp"

namespace qtutor {

namespace {
void require_axis(const Vec3& axis) {
    if (axis.is_zero()) throw MathError("the rotation axis must not be the zero vector");
}
} // namespace

Quaternion rotation_quaternion(const Vec3& axis, const Angle& angle) {
    require_axis(axis);
    const Angle half = angle.half();
    return Quaternion::from_parts(cos_of(half), sin_of(half) * normalized(axis));
}

Vec3 rotate(const Quaternion& q, const Vec3& v) { return (q * Quaternion::pure(v) * conjugate(q)).vector(); }

Matrix3 rotation_matrix(const Quaternion& q) {
    const Number one(1);
    const Number two(2);
    const auto& [w, x, y, z] = q;
    Matrix3 m;
    m.rows = {{{one - two * y * y - two * z * z, two * x * y - two * w * z, two * x * z + two * w * y},
               {two * x * y + two * w * z, one - two * x * x - two * z * z, two * y * z - two * w * x},
               {two * x * z - two * w * y, two * y * z + two * w * x, one - two * x * x - two * y * y}}};
    return m;
}

Matrix3 rodrigues_matrix(const Vec3& axis, const Angle& angle) {
    require_axis(axis);
    const Matrix3 skew = Matrix3::skew(normalized(axis));
    return Matrix3::identity() + sin_of(angle) * skew + (Number(1) - cos_of(angle)) * (skew * skew);
}

} // namespace qtutor
