#include "qtutor/core/check/mistakes.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <string>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/check/kind_mistakes.hpp"
#include "qtutor/core/kinds/kind_registry.hpp"
#include "qtutor/core/math/matrix3.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/core/math/trig.hpp"
#include "qtutor/core/math/vec3.hpp"

namespace qtutor::mistakes {

namespace {

// Its size follows from the rows, so a new row needs nothing else.
constexpr auto keys = std::to_array<std::string_view>({
    "parts.scalar_last",
    "from_parts.scalar_last",
    "norm.is_length",
    "norm.negative_squares",
    "norm.vector_only",
    "length.is_norm",
    "length.negative_squares",
    "length.vector_only",
    "normalize.divide_by_norm",
    "conjugate.real_negated",
    "conjugate.unchanged",
    "conjugate.real_only",
    "inverse.no_conjugate",
    "inverse.divide_by_length",
    "inverse.real_negated",
    "inverse.no_divide",
    "inverse.unchanged",
    "dot.as_product",
    "dot.vector_only",
    "add.difference",
    "combine.sign_slip",
    "product.order",
    "product.no_cross",
    "product.j_cofactor_sign",
    "product.dot_plus",
    "product.componentwise",
    "rotation.full_angle",
    "rotation.axis_not_normalized",
    "rotation.sin_cos_swapped",
    "rotation.degrees_as_radians",
    "exp.no_sin",
    "angle.no_acos",
    "angle.radians",
    "angle.not_normalized",
    "angle.doubled",
    "angle.supplement",
    "vector.zero_last",
    "rotate.conjugate_first",
    "rotate.no_conjugate",
    "rotate.not_normalized",
    "rotate.half_product",
    "matrix.transposed",
    "matrix.not_normalized",
    "rodrigues.transposed",
    "rodrigues.axis_not_normalized",
    "rodrigues.half_angle",
    "rodrigues.degrees_as_radians",
    "rodrigues.sin_cos_swapped",
    "units.commuted",
    "compose.order",
    "compose.added_angles",
    "from_matrix.transposed",
    "from_matrix.not_divided",
    "from_matrix.root_not_halved",
    "axis_angle.no_double",
    "axis_angle.not_divided",
    "axis_angle.radians",
    "axis_angle.over_half_turn",
});

using solvers::values_of;

bool same_values(const std::vector<Number>& a, const std::vector<Number>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!(a[i] == b[i])) return false;
    }
    return true;
}

std::vector<Number> negated(std::vector<Number> values) {
    for (auto& v : values) v = -v;
    return values;
}

// An angle whose number of degrees is taken as radians, as a calculator in radian
// mode does: cos(45) = cos(45 rad).
Number cos_as_radians(const Angle& a) { return Number::approximate(std::cos(a.degrees.to_double())); }
Number sin_as_radians(const Angle& a) { return Number::approximate(std::sin(a.degrees.to_double())); }

// The unit quaternion the solvers work with: q itself when N(q) = 1, else q/L(q).
Quaternion unit_of(const Quaternion& q) { return norm_squared(q) == Number(1) ? q : normalized(q); }

// Σ c·|c|: squares that keep the sign, as in (−3)² = −9.
Number signed_squares(const Quaternion& q) {
    Number sum(0);
    for (const auto& c : q.components()) sum += c * c.abs();
    return sum;
}

// [cos, v sin] of one half angle, with the axis as given (normalized or not).
Quaternion half_angle_quaternion(const Number& c, const Number& s, const Vec3& axis) {
    return Quaternion::from_parts(c, s * axis);
}

// I + sin·Skew(v) + (1 − cos)·Skew²(v).
Matrix3 rodrigues_with(const Vec3& v, const Number& sin_theta, const Number& cos_theta) {
    const Matrix3 skew = Matrix3::skew(v);
    return Matrix3::identity() + sin_theta * skew + (Number(1) - cos_theta) * (skew * skew);
}

Vec3 sandwich(const Quaternion& left, const Vec3& u, const Quaternion& right) {
    return (left * Quaternion::pure(u) * right).vector();
}

// The rotation of rotate: the given quaternion (normalized), or that of the axis and angle.
Quaternion rotation_of(const Problem& p) {
    if (!p.quaternions.empty()) return unit_of(p.quaternions[0]);
    return rotation_quaternion(p.axis.value(), p.angle.value());
}

void transposed_mistake(Collector& c, const Matrix3& right, const std::string& prefix) {
    c.add(prefix + ".transposed", [&] { return values_of(transpose(right)); });
}

} // namespace

void Collector::add(std::string_view key, const std::function<std::vector<Number>()>& compute) {
    add(key, m_shape, compute);
}

void Collector::add(std::string_view key, AnswerShape shape, const std::function<std::vector<Number>()>& compute) {
    std::vector<Number> values;
    try {
        values = compute();
        for (const auto& v : values) (void)v.sign(); // where huge exact numbers overflow
    } catch (const Error&) {
        return;
    }
    if (shape == m_shape && indistinguishable(values, m_right)) return;
    for (const auto& m : m_mistakes) {
        if (m.shape == shape && indistinguishable(values, m.values)) return;
    }
    m_mistakes.push_back(Mistake{std::string(key), shape, std::move(values)});
}

bool Collector::indistinguishable(const std::vector<Number>& a, const std::vector<Number>& b) const {
    return same_values(a, b) || (m_rotation && same_values(a, negated(b)));
}

void parts_mistakes(Collector& c, const Problem& p) {
    const Quaternion& q = p.quaternions.at(0);
    c.add("parts.scalar_last", [&] { return std::vector<Number>{q.z, q.w, q.x, q.y}; });
}

void from_parts_mistakes(Collector& c, const Problem& p) {
    const Number& r = p.scalars.at(0);
    const Vec3& v = p.vector.value();
    c.add("from_parts.scalar_last", [&] { return std::vector<Number>{v.x, v.y, v.z, r}; });
}

void norm_mistakes(Collector& c, const Problem& p) {
    const Quaternion& q = p.quaternions.at(0);
    c.add("norm.is_length", [&] { return std::vector<Number>{length(q)}; });
    c.add("norm.negative_squares", [&] { return std::vector<Number>{signed_squares(q)}; });
    c.add("norm.vector_only", [&] { return std::vector<Number>{norm_squared(Quaternion::pure(q.vector()))}; });
}

void length_mistakes(Collector& c, const Problem& p) {
    const Quaternion& q = p.quaternions.at(0);
    c.add("length.is_norm", [&] { return std::vector<Number>{norm_squared(q)}; });
    c.add("length.negative_squares", [&] { return std::vector<Number>{signed_squares(q).sqrt()}; });
    c.add("length.vector_only", [&] { return std::vector<Number>{length(Quaternion::pure(q.vector()))}; });
}

void normalize_mistakes(Collector& c, const Problem& p) {
    const Quaternion& q = p.quaternions.at(0);
    c.add("normalize.divide_by_norm", [&] { return values_of(q / norm_squared(q)); });
}

void conjugate_mistakes(Collector& c, const Problem& p) {
    const Quaternion& q = p.quaternions.at(0);
    c.add("conjugate.real_negated", [&] { return values_of(-q); });
    c.add("conjugate.unchanged", [&] { return values_of(q); });
    c.add("conjugate.real_only", [&] { return values_of(-conjugate(q)); });
}

void inverse_mistakes(Collector& c, const Problem& p) {
    const Quaternion& q = p.quaternions.at(0);
    c.add("inverse.no_conjugate", [&] { return values_of(q / norm_squared(q)); });
    c.add("inverse.divide_by_length", [&] { return values_of(conjugate(q) / length(q)); });
    c.add("inverse.real_negated", [&] { return values_of(-q / norm_squared(q)); });
    c.add("inverse.no_divide", [&] { return values_of(conjugate(q)); });
    c.add("inverse.unchanged", [&] { return values_of(q); });
}

void dot_mistakes(Collector& c, const Problem& p) {
    const Quaternion& q1 = p.quaternions.at(0);
    const Quaternion& q2 = p.quaternions.at(1);
    c.add("dot.as_product", AnswerShape::Quaternion, [&] { return values_of(q1 * q2); });
    c.add("dot.as_product", [&] { return std::vector<Number>{(q1 * q2).w}; });
    c.add("dot.vector_only", [&] { return std::vector<Number>{dot(q1.vector(), q2.vector())}; });
}

void add_mistakes(Collector& c, const Problem& p) {
    const Quaternion& q1 = p.quaternions.at(0);
    const Quaternion& q2 = p.quaternions.at(1);
    c.add("add.difference", [&] { return values_of(q1 - q2); });
}

void combine_mistakes(Collector& c, const Problem& p) {
    const Number& a = p.scalars.at(0);
    const Number& b = p.scalars.at(1);
    const Quaternion& q1 = p.quaternions.at(0);
    const Quaternion& q2 = p.quaternions.at(1);
    c.add("combine.sign_slip", [&] { return values_of(a * q1 - b * q2); });
}

void product_mistakes(Collector& c, const Problem& p) {
    const Quaternion& q1 = p.quaternions.at(0);
    const Quaternion& q2 = p.quaternions.at(1);
    const Vec3 v1 = q1.vector();
    const Vec3 v2 = q2.vector();
    const Vec3 scaled = q1.w * v2 + q2.w * v1;
    const Vec3 cr = cross(v1, v2);
    c.add("product.order", [&] { return values_of(q2 * q1); });
    c.add("product.no_cross", [&] { return values_of(Quaternion::from_parts(q1.w * q2.w - dot(v1, v2), scaled)); });
    c.add("product.j_cofactor_sign", [&] {
        return values_of(Quaternion::from_parts(q1.w * q2.w - dot(v1, v2), scaled + Vec3{cr.x, -cr.y, cr.z}));
    });
    c.add("product.dot_plus", [&] { return values_of(Quaternion::from_parts(q1.w * q2.w + dot(v1, v2), scaled + cr)); });
    c.add("product.componentwise",
          [&] { return values_of(Quaternion{q1.w * q2.w, q1.x * q2.x, q1.y * q2.y, q1.z * q2.z}); });
}

void rotation_mistakes(Collector& c, const Problem& p) {
    const Vec3& axis = p.axis.value();
    const Angle& angle = p.angle.value();
    const Vec3 unit = normalized(axis);
    const Angle half = angle.half();
    c.add("rotation.full_angle", [&] { return values_of(half_angle_quaternion(cos_of(angle), sin_of(angle), unit)); });
    c.add("rotation.axis_not_normalized", [&] { return values_of(half_angle_quaternion(cos_of(half), sin_of(half), axis)); });
    c.add("rotation.sin_cos_swapped", [&] { return values_of(half_angle_quaternion(sin_of(half), cos_of(half), unit)); });
    c.add("rotation.degrees_as_radians",
          [&] { return values_of(half_angle_quaternion(cos_as_radians(half), sin_as_radians(half), unit)); });
}

void angle_mistakes(Collector& c, const Problem& p) {
    const Quaternion& q1 = p.quaternions.at(0);
    const Quaternion& q2 = p.quaternions.at(1);
    const Number d = dot(unit_of(q1), unit_of(q2));
    c.add("angle.no_acos", [&] { return std::vector<Number>{d}; });
    c.add("angle.radians", [&] {
        return std::vector<Number>{Number::approximate(acos_of(d).degrees.to_double() * std::numbers::pi / 180.0)};
    });
    c.add("angle.not_normalized", [&] { return std::vector<Number>{acos_of(dot(q1, q2)).degrees}; });
    // Twice the angle (the rotation between the two orientations turns by about that), and
    // 180° − θ, the angle with −q₂, which is the same rotation as q₂.
    c.add("angle.doubled", [&] { return std::vector<Number>{Number(2) * acos_of(d).degrees}; });
    c.add("angle.supplement", [&] { return std::vector<Number>{Number(180) - acos_of(d).degrees}; });
}

void vector_mistakes(Collector& c, const Problem& p) {
    const Vec3& v = p.vector.value();
    c.add("vector.zero_last", [&] { return std::vector<Number>{v.x, v.y, v.z, Number(0)}; });
}

void rotate_mistakes(Collector& c, const Problem& p) {
    const Vec3& u = p.vector.value();
    const Quaternion q = rotation_of(p);
    const Quaternion qt = conjugate(q);
    c.add("rotate.conjugate_first", [&] { return values_of(sandwich(qt, u, q)); });
    c.add("rotate.no_conjugate", [&] { return values_of(sandwich(q, u, q)); });
    if (!p.quaternions.empty()) {
        const Quaternion& raw = p.quaternions[0];
        c.add("rotate.not_normalized", [&] { return values_of(sandwich(raw, u, conjugate(raw))); });
    }
    // Only the first product, q[0, u⃗], without q̃: a quaternion whose real part is not 0
    // (with −q̂ • u⃗ = 0 it would read as a vector, and be no quaternion given for one).
    std::optional<Quaternion> half_product;
    try {
        half_product = q * Quaternion::pure(u);
        if (half_product->w.sign() == 0) half_product.reset();
    } catch (const Error&) {
        // too large for exact arithmetic: no such mistake to name
    }
    if (half_product) c.add("rotate.half_product", AnswerShape::Quaternion, [&] { return values_of(*half_product); });
    if (!p.quaternions.empty()) return;
    const Vec3& axis = p.axis.value();
    const Angle& angle = p.angle.value();
    const Vec3 unit = normalized(axis);
    const Angle half = angle.half();
    const auto rotate_by = [&](const Quaternion& r) { return values_of(sandwich(r, u, conjugate(r))); };
    c.add("rotation.full_angle", [&] { return rotate_by(half_angle_quaternion(cos_of(angle), sin_of(angle), unit)); });
    c.add("rotation.axis_not_normalized", [&] { return rotate_by(half_angle_quaternion(cos_of(half), sin_of(half), axis)); });
    c.add("rotation.sin_cos_swapped", [&] { return rotate_by(half_angle_quaternion(sin_of(half), cos_of(half), unit)); });
    c.add("rotation.degrees_as_radians",
          [&] { return rotate_by(half_angle_quaternion(cos_as_radians(half), sin_as_radians(half), unit)); });
}

void exp_mistakes(Collector& c, const Problem& p) {
    rotation_mistakes(c, p);
    // e^((θ/2)v̂) read as [cos(θ/2), v̂]: the sine of the half angle left out of the vector part.
    const Angle half = p.angle.value().half();
    c.add("exp.no_sin", [&] { return values_of(Quaternion::from_parts(cos_of(half), normalized(p.axis.value()))); });
}

void matrix_mistakes(Collector& c, const Problem& p) {
    const Quaternion& q = p.quaternions.at(0);
    transposed_mistake(c, rotation_matrix(unit_of(q)), "matrix");
    c.add("matrix.not_normalized", [&] { return values_of(rotation_matrix(q)); });
}

void rodrigues_mistakes(Collector& c, const Problem& p) {
    const Vec3& axis = p.axis.value();
    const Angle& angle = p.angle.value();
    const Vec3 unit = normalized(axis);
    const Angle half = angle.half();
    transposed_mistake(c, rodrigues_matrix(axis, angle), "rodrigues");
    c.add("rodrigues.axis_not_normalized", [&] { return values_of(rodrigues_with(axis, sin_of(angle), cos_of(angle))); });
    c.add("rodrigues.half_angle", [&] { return values_of(rodrigues_with(unit, sin_of(half), cos_of(half))); });
    c.add("rodrigues.degrees_as_radians",
          [&] { return values_of(rodrigues_with(unit, sin_as_radians(angle), cos_as_radians(angle))); });
    c.add("rodrigues.sin_cos_swapped", [&] { return values_of(rodrigues_with(unit, cos_of(angle), sin_of(angle))); });
}

namespace {

// The product of signed units left to right, two different units taken in the cyclic
// order whatever their order (j i = k, as if i j). Every slip with units changes only the
// sign (the unit itself follows from the units multiplied, whatever the signs), so one
// named mistake is all that can be told apart from the right answer: this one.
Quaternion commuted_units(const std::vector<Quaternion>& factors) {
    const auto sign_of = [](const Quaternion& u) { return (u.w + u.x + u.y + u.z).sign(); };
    Quaternion value = factors.at(0);
    for (std::size_t n = 1; n < factors.size(); ++n) {
        const Quaternion& f = factors[n];
        Quaternion next = value * f;
        if (value.w.is_zero() && f.w.is_zero()) {
            if (next.w.is_zero()) {
                const int sign = sign_of(value) * sign_of(f);
                const Quaternion a = sign_of(value) < 0 ? -value : value;
                const Quaternion b = sign_of(f) < 0 ? -f : f;
                const Quaternion cyclic = sign_of(a * b) > 0 ? a * b : b * a;
                next = sign < 0 ? -cyclic : cyclic;
            }
        }
        value = next;
    }
    return value;
}

} // namespace

void units_mistakes(Collector& c, const Problem& p) {
    c.add("units.commuted", [&] { return values_of(commuted_units(p.units)); });
}

void compose_mistakes(Collector& c, const Problem& p) {
    const Quaternion q1 = rotation_quaternion(p.axis.value(), p.angle.value());
    const Quaternion q2 = rotation_quaternion(p.axis2.value(), p.angle2.value());
    c.add("compose.order", [&] { return values_of(q1 * q2); });
    // The angles added as if both turns were about one axis: about the second axis, or the first.
    const Angle sum = Angle::from_degrees(p.angle->degrees + p.angle2->degrees);
    c.add("compose.added_angles", [&] { return values_of(rotation_quaternion(*p.axis2, sum)); });
    c.add("compose.added_angles", [&] { return values_of(rotation_quaternion(*p.axis, sum)); });
}

void from_matrix_mistakes(Collector& c, const Problem& p) {
    const Matrix3& r = *p.matrix;
    const int branch = shepperd_branch(r);
    // Rᵀ for R: the inverse rotation, q̃.
    c.add("from_matrix.transposed", [&] { return values_of(quaternion_of_matrix(transpose(r))); });
    // The three other components left as R₃₂ − R₂₃ ..., not divided by 4 times the root one.
    c.add("from_matrix.not_divided", [&] {
        const Quaternion q = shepperd_quaternion(r, branch);
        const Number four_root = Number(4) * q.components()[static_cast<std::size_t>(branch)];
        std::array<Number, 4> v = q.components();
        for (std::size_t n = 0; n < 4; ++n) {
            if (n != static_cast<std::size_t>(branch)) v[n] = v[n] * four_root;
        }
        return values_of(with_positive_sign({v[0], v[1], v[2], v[3]}));
    });
    // √(1 + t) without the ½ (and the others divided by 4 times that).
    c.add("from_matrix.root_not_halved", [&] {
        const Quaternion q = shepperd_quaternion(r, branch);
        std::array<Number, 4> v = q.components();
        for (std::size_t n = 0; n < 4; ++n) v[n] = n == static_cast<std::size_t>(branch) ? v[n] * Number(2) : v[n] / Number(2);
        return values_of(with_positive_sign({v[0], v[1], v[2], v[3]}));
    });
}

void axis_angle_mistakes(Collector& c, const Problem& p) {
    const AxisAndAngle right = rotation_axis_angle(p.quaternions.at(0));
    const auto with_angle = [](const Vec3& axis, const Number& degrees) {
        std::vector<Number> values = values_of(axis);
        values.push_back(degrees);
        return values;
    };
    // acos(w) is θ/2.
    c.add("axis_angle.no_double", [&] { return with_angle(right.axis, right.angle.half().degrees); });
    // v⃗ = v̂ sin(θ/2) given as the axis (of the unit q with w ≥ 0).
    c.add("axis_angle.not_divided", [&] { return with_angle(sin_of(right.angle.half()) * right.axis, right.angle.degrees); });
    c.add("axis_angle.radians", [&] {
        return with_angle(right.axis, Number::approximate(right.angle.degrees.to_double() * std::numbers::pi / 180.0));
    });
    // The sign of q not chosen: −v̂ and 360° − θ, the same rotation beyond 180° (at 180°
    // it is −v̂ with 180°, which is right).
    if (right.angle.degrees == Number(180)) return;
    c.add("axis_angle.over_half_turn", [&] { return with_angle(-right.axis, Number(360) - right.angle.degrees); });
}

} // namespace qtutor::mistakes

namespace qtutor {

std::span<const std::string_view> all_mistake_keys() { return mistakes::keys; }

std::vector<Mistake> common_mistakes(const Problem& p) { return common_mistakes(p, solve(p).answer); }

std::vector<Mistake> common_mistakes(const Problem& p, const Answer& right) {
    const bool rotation = kind_info(p.kind).negated == NegatedAnswer::SameRotation;
    mistakes::Collector c(right.values, right.shape, rotation);
    kind_behaviour(p.kind).mistakes(c, p);
    return c.take();
}

} // namespace qtutor
