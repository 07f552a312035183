#include "qtutor/core/solve/exponential.hpp"

#include <numbers>

#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/names.hpp"
#include "qtutor/core/solve/rotation_quaternion.hpp"
#include "qtutor/core/math/trig.hpp"

namespace qtutor::solvers {

namespace {

// (π/4)v̂: the exponent, its angle in parentheses unless it is a bare symbol.
Expr exponent(const Expr& angle) {
    const Expr factor = angle->kind == ExprKind::Symbol ? angle : ex::paren(angle);
    return ex::product({factor, names::hat("v")});
}

} // namespace

Expr radians_of(const Angle& angle) {
    const Number r = angle.radians_over_pi();
    if (r.is_exact() && r.exact().is_rational()) {
        const Rational k = r.exact().rational();
        if (k.is_zero()) return ex::num(0);
        const Rational top = k.abs() * Rational(k.den());
        const Expr numerator = top == Rational(1) ? names::pi() : ex::product({ex::num(top), names::pi()});
        const Expr value = k.is_integer() ? numerator : ex::frac(numerator, ex::num(k.den()));
        return k.sign() < 0 ? ex::neg(value) : value;
    }
    return ex::num(Number::approximate(angle.radians()));
}

Solution solve_exp(const Vec3& axis, const Angle& angle) {
    const AxisWork axis_work = axis_normalization(axis);
    const Angle half = angle.half();
    const Number c = cos_of(half);
    const Number s = sin_of(half);
    const Quaternion q = rotation_quaternion(axis, angle);
    const Expr v_hat = names::hat("v");

    Solution sol;
    sol.given = ex::list({given_angle(angle), named(names::arrow("v"), vector_literal(axis))});
    sol.steps.push_back(half_angle_step(angle));
    sol.steps.push_back(axis_work.step);
    sol.steps.push_back(step("exp.radians", ex::list({chain({names::theta(), degrees_of(angle), radians_of(angle)}),
                                                      chain({names::half_theta(), degrees_of(half), radians_of(half)})})));
    sol.steps.push_back(half_angle_trig_step(angle));

    std::vector<Expr> terms;
    if (!c.is_zero()) terms.push_back(ex::num(c));
    if (!s.is_zero()) terms.push_back(scaled(s, v_hat));
    if (terms.empty()) terms.push_back(ex::num(0));
    const Expr cos_sin = terms.size() == 1 ? terms.front() : ex::sum(std::move(terms));
    sol.steps.push_back(step("exp.cos_sin_form",
                             chain({names::q(),
                                    ex::sum({ex::apply(Function::Cos, names::half_theta()),
                                             ex::product({v_hat, ex::apply(Function::Sin, names::half_theta())})}),
                                    cos_sin})));

    const Expr exponential = ex::power(names::e(), exponent(radians_of(half)));
    sol.steps.push_back(step("exp.exponential",
                             chain({names::q(), ex::power(names::e(), exponent(names::half_theta())), exponential})));
    sol.steps.push_back(assemble_step(angle, axis_work));

    // Section 8 says e = 2.7; e ≈ 2.71828.
    sol.notes.push_back(step("exp.note.e", chain({names::e(), ex::num(Number::approximate(std::numbers::e))})));
    sol.answer = make_answer(AnswerShape::Quaternion, values_of(q), {},
                             chain({names::q(), exponential, quaternion_literal(q)}));
    return sol;
}

} // namespace qtutor::solvers
