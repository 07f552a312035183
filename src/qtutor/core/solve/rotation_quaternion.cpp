#include "qtutor/core/solve/rotation_quaternion.hpp"

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/names.hpp"
#include "qtutor/core/math/trig.hpp"

namespace qtutor::solvers {

AxisWork axis_normalization(const Vec3& axis) {
    if (axis.is_zero()) throw MathError("the rotation axis must not be the zero vector");
    const Expr v = names::arrow("v");
    const Expr v_hat = names::hat("v");
    const Number square = length_squared(axis);
    const Number len = length(axis);

    std::vector<Expr> squares;
    for (const auto& c : axis.components()) squares.push_back(squared(c));
    std::vector<Expr> length_items{ex::norm(v), ex::sqrt(ex::sum(std::move(squares)))};
    for (auto& item : root_items(square, len)) length_items.push_back(std::move(item));
    Step length_step = step("rotation.axis_length", chain(std::move(length_items)));

    AxisWork work;
    work.unit = normalized(axis);
    const bool root_divisor = !(len.is_exact() && len.exact().is_rational());
    for (const auto& c : work.unit.components()) {
        work.forms.push_back(root_divisor ? root_form(c) : NumberForm::Textbook);
    }
    work.literal = vector_literal(work.unit, work.forms);
    if (square == Number(1)) {
        work.step = step("rotation.axis_unit", chain({v_hat, v, work.literal}), {std::move(length_step)});
    } else {
        work.step = step("rotation.axis_normalize",
                         chain({v_hat, ex::frac(v, ex::norm(v)), ex::frac(vector_literal(axis), ex::num(len)), work.literal}),
                         {std::move(length_step)});
    }
    return work;
}

Step half_angle_step(const Angle& angle) {
    return step("rotation.half_angle",
                chain({names::half_theta(), ex::frac(degrees_of(angle), ex::num(2)), degrees_of(angle.half())}));
}

Step half_angle_trig_step(const Angle& angle) {
    const Angle half = angle.half();
    const Number c = cos_of(half);
    const Number s = sin_of(half);
    const Expr cos_half = ex::apply(Function::Cos, names::half_theta());
    const Expr sin_half = ex::apply(Function::Sin, names::half_theta());
    if (c.is_exact() && s.is_exact() && c == s) {
        // Example 6.1: sin(θ/2) = cos(θ/2) = √2/2.
        return step("rotation.half_angle_trig", chain({sin_half, cos_half, ex::num(c)}));
    }
    return step("rotation.half_angle_trig",
                ex::list({chain({cos_half, ex::apply(Function::Cos, degrees_of(half)), ex::num(c)}),
                          chain({sin_half, ex::apply(Function::Sin, degrees_of(half)), ex::num(s)})}));
}

Step assemble_step(const Angle& angle, const AxisWork& axis) {
    const Angle half = angle.half();
    const Number c = cos_of(half);
    const Number s = sin_of(half);
    const Quaternion q = Quaternion::from_parts(c, s * axis.unit);
    return step("rotation.assemble",
                chain({names::q(),
                       ex::quaternion({ex::apply(Function::Cos, degrees_of(half)),
                                       ex::product({names::hat("v"), ex::apply(Function::Sin, degrees_of(half))})}),
                       ex::quaternion({ex::num(c), ex::product({paren_num(s), axis.literal})}), quaternion_literal(q)}));
}

RotationWork rotation_steps(const Vec3& axis, const Angle& angle) {
    const AxisWork axis_work = axis_normalization(axis);
    RotationWork work;
    work.value = rotation_quaternion(axis, angle);
    work.steps.push_back(step(
        "rotation.formula",
        ex::list({ex::equals({names::q(), ex::quaternion({ex::apply(Function::Cos, names::half_theta()),
                                                          ex::product({names::hat("v"),
                                                                       ex::apply(Function::Sin, names::half_theta())})})}),
                  ex::equals({names::hat("v"), ex::frac(names::arrow("v"), ex::norm(names::arrow("v")))})})));
    work.steps.push_back(axis_work.step);
    work.steps.push_back(half_angle_step(angle));
    work.steps.push_back(half_angle_trig_step(angle));
    work.steps.push_back(assemble_step(angle, axis_work));
    return work;
}

Solution solve_rotation(const Vec3& axis, const Angle& angle) {
    RotationWork work = rotation_steps(axis, angle);
    Solution s;
    s.given = ex::list({given_angle(angle), named(names::arrow("v"), vector_literal(axis))});
    s.steps = std::move(work.steps);
    s.answer = make_answer(AnswerShape::Quaternion, values_of(work.value), {}, named(names::q(), quaternion_literal(work.value)));
    return s;
}

} // namespace qtutor::solvers
