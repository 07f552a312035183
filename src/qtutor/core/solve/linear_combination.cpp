#include "qtutor/core/solve/linear_combination.hpp"

#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/literals.hpp"
#include "qtutor/core/solve/names.hpp"

namespace qtutor::solvers {

Solution solve_add(const Quaternion& q1, const Quaternion& q2) {
    const Quaternion total = q1 + q2;
    const Expr lhs = ex::sum({names::q("1"), names::q("2")});
    std::vector<Expr> sums;
    const auto c1 = q1.components();
    const auto c2 = q2.components();
    for (std::size_t i = 0; i < 4; ++i) sums.push_back(ex::sum({ex::num(c1[i]), ex::num(c2[i])}));
    Solution s;
    s.given = ex::list({given_quaternion(names::q("1"), q1), given_quaternion(names::q("2"), q2)});
    s.steps.push_back(step("add.componentwise",
                           chain({lhs, ex::sum({quaternion_literal(q1), quaternion_literal(q2)}),
                                  ex::quaternion(std::move(sums)), quaternion_literal(total)})));
    s.answer = make_answer(AnswerShape::Quaternion, values_of(total), {}, named(lhs, quaternion_literal(total)));
    return s;
}

Solution solve_combine(const Number& a, const Quaternion& q1, const Number& b, const Quaternion& q2) {
    const Quaternion left = a * q1;
    const Quaternion right = b * q2;
    const Quaternion total = left + right;
    // b < 0 is written as subtraction: 3q₁ − 2q₂ and [6,3,0,−3] − [6,2,−4,2].
    const Number b_abs = b.sign() < 0 ? -b : b;
    const auto combination = [&](const Expr& first, const Expr& second) {
        const Expr second_term = b.sign() < 0 ? ex::neg(scaled(b_abs, second)) : scaled(b, second);
        return ex::sum({scaled(a, first), second_term});
    };
    const Expr lhs = combination(names::q("1"), names::q("2"));
    const Expr scaled_right = quaternion_literal(b_abs * q2);
    Solution s;
    s.given = ex::list({named(names::scalar("a"), ex::num(a)), given_quaternion(names::q("1"), q1),
                        named(names::scalar("b"), ex::num(b)), given_quaternion(names::q("2"), q2)});
    s.steps.push_back(step(
        "combine.scale_and_add",
        chain({lhs, combination(quaternion_literal(q1), quaternion_literal(q2)),
               ex::sum({quaternion_literal(left), b.sign() < 0 ? ex::neg(scaled_right) : scaled_right}),
               quaternion_literal(total)})));
    s.answer = make_answer(AnswerShape::Quaternion, values_of(total), {}, named(lhs, quaternion_literal(total)));
    return s;
}

} // namespace qtutor::solvers
