#include "qtutor/core/solve/inverse.hpp"

#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/conjugate.hpp"
#include "qtutor/core/solve/literals.hpp"
#include "qtutor/core/solve/names.hpp"
#include "qtutor/core/solve/norm.hpp"

namespace qtutor::solvers {

namespace {

// [c₀/N, c₁/N, ...] as the unreduced fractions of Example 4.2, or nothing when
// the components are not all integers or every fraction is already reduced.
Expr unreduced_quotients(const Quaternion& conj, const Number& n) {
    if (!is_integer(n)) return {};
    const Integer divisor = n.exact().rational().num();
    std::vector<Expr> items;
    bool reducible = false;
    for (const auto& c : conj.components()) {
        if (!is_integer(c)) return {};
        const Integer numerator = c.is_zero() ? Integer(0) : c.exact().rational().num();
        if (numerator.is_zero()) {
            items.push_back(ex::num(0));
            continue;
        }
        if (!gcd(numerator, divisor).is_one()) reducible = true;
        items.push_back(ex::frac(ex::num(numerator), ex::num(divisor)));
    }
    if (!reducible) return {};
    return ex::quaternion(std::move(items));
}

} // namespace

Solution solve_inverse(const Quaternion& q) {
    refuse_zero_quaternion(q, Kind::Inverse);
    const Number n = norm_squared(q);
    const Quaternion conj = conjugate(q);
    const Quaternion inv = inverse(q);
    Solution s;
    s.given = ex::list({given_quaternion(names::q(), q)});
    s.steps.push_back(norm_step(q, names::q()));
    s.steps.push_back(conjugate_step(q, names::q_tilde()));
    std::vector<Expr> items{names::q_inverse(), ex::frac(names::q_tilde(), names::norm_of(names::q())),
                            ex::frac(names::q_tilde(), ex::num(n))};
    if (Expr unreduced = unreduced_quotients(conj, n)) items.push_back(unreduced);
    items.push_back(quaternion_literal(inv));
    s.steps.push_back(step("inverse.divide", chain(std::move(items))));
    if (n == Number(1)) {
        // The chapter's note after Example 6.3, corrected: q⁻¹ = q̃/N(q) = q̃ for a unit quaternion.
        s.notes.push_back(step("inverse.note.unit", ex::equals({names::q_inverse(), names::q_tilde()})));
    }
    s.answer = make_answer(AnswerShape::Quaternion, values_of(inv), {}, named(names::q_inverse(), quaternion_literal(inv)));
    return s;
}

} // namespace qtutor::solvers
