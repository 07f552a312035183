#include "qtutor/core/math/rotation.hpp"

#include <array>
#include <cmath>
#include <optional>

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

bool is_rotation_matrix(const Matrix3& m) {
    return transpose(m) * m == Matrix3::identity() && determinant(m) == Number(1);
}

int shepperd_branch(const Matrix3& r) {
    const std::array<Number, 4> candidates{r.at(0, 0) + r.at(1, 1) + r.at(2, 2), r.at(0, 0), r.at(1, 1), r.at(2, 2)};
    int best = 0;
    for (int n = 1; n < 4; ++n) {
        const Number& c = candidates[static_cast<std::size_t>(n)];
        const Number& b = candidates[static_cast<std::size_t>(best)];
        const bool larger = c.is_exact() && b.is_exact() ? c.exact() > b.exact() : c.to_double() > b.to_double() + 1e-12;
        if (larger) best = n;
    }
    return best;
}

Number exact_or_approximate_sqrt(const Number& x) {
    if (x.is_exact() && !x.exact().is_rational() && x.sign() >= 0) {
        if (const std::optional<Exact> root = denested_sqrt(x.exact())) return *root;
        return Number::approximate(std::sqrt(x.to_double()));
    }
    return x.sqrt();
}

AxisAndAngle rotation_axis_angle(const Quaternion& q) {
    const Number n = norm_squared(q);
    if (n.is_zero()) throw MathError("the zero quaternion is not a rotation");
    Quaternion unit = n == Number(1) ? q : normalized(q);
    if (unit.w.sign() < 0) unit = -unit;
    const Number half_sin = exact_or_approximate_sqrt(Number(1) - unit.w * unit.w);
    if (half_sin.is_zero() || unit.vector().is_zero() || (!half_sin.is_exact() && half_sin.to_double() < 1e-12)) {
        throw MathError("q = [1, 0, 0, 0] turns by θ = 0: every axis is as good, so there is no axis to find");
    }
    // ½θ = acos(w): exact for the cosines of multiples of 15°.
    const Angle half = acos_of(unit.w);
    return {(Number(1) / half_sin) * unit.vector(), Angle::from_degrees(Number(2) * half.degrees)};
}

Quaternion shepperd_quaternion(const Matrix3& r, int branch) {
    const Number one(1);
    const auto e = [&](int row, int col) { return r.at(row - 1, col - 1); };
    // The branch's component c = ½√(1 ± R₁₁ ± R₂₂ ± R₃₃) (the signs + for the component's own entry).
    const std::array<int, 3> sign{branch == 0 || branch == 1 ? 1 : -1, branch == 0 || branch == 2 ? 1 : -1,
                                  branch == 0 || branch == 3 ? 1 : -1};
    const Number square = one + Number(sign[0]) * e(1, 1) + Number(sign[1]) * e(2, 2) + Number(sign[2]) * e(3, 3);
    const Number c = exact_or_approximate_sqrt(square) / Number(2);
    const Number four_c = Number(4) * c;
    // 4wx = R₃₂ − R₂₃, 4wy = R₁₃ − R₃₁, 4wz = R₂₁ − R₁₂, 4xy = R₁₂ + R₂₁, 4xz = R₁₃ + R₃₁, 4yz = R₂₃ + R₃₂.
    const Number wx = (e(3, 2) - e(2, 3)) / four_c;
    const Number wy = (e(1, 3) - e(3, 1)) / four_c;
    const Number wz = (e(2, 1) - e(1, 2)) / four_c;
    const Number xy = (e(1, 2) + e(2, 1)) / four_c;
    const Number xz = (e(1, 3) + e(3, 1)) / four_c;
    const Number yz = (e(2, 3) + e(3, 2)) / four_c;
    switch (branch) {
    case 0: return {c, wx, wy, wz};
    case 1: return {wx, c, xy, xz};
    case 2: return {wy, xy, c, yz};
    default: return {wz, xz, yz, c};
    }
}

Quaternion with_positive_sign(const Quaternion& q) {
    for (const Number& c : q.components()) {
        if (!c.is_zero()) return c.sign() < 0 ? -q : q;
    }
    return q;
}

Quaternion quaternion_of_matrix(const Matrix3& r) { return with_positive_sign(shepperd_quaternion(r, shepperd_branch(r))); }

} // namespace qtutor
