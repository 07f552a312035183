#include "qtutor/core/solve/units.hpp"

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/literals.hpp"
#include "qtutor/core/solve/names.hpp"

namespace qtutor::solvers {

namespace {

// A signed unit: which of 1, i, j, k (0 to 3) and its sign.
struct SignedUnit {
    std::size_t unit = 0;
    int sign = 1;
};

// ±1, ±i, ±j or ±k as a quaternion.
Quaternion basis(std::size_t unit, int sign = 1) {
    Quaternion q{Number(0), Number(0), Number(0), Number(0)};
    (unit == 0 ? q.w : unit == 1 ? q.x : unit == 2 ? q.y : q.z) = Number(sign);
    return q;
}

SignedUnit signed_unit(const Quaternion& q) {
    const auto c = q.components();
    for (std::size_t u = 0; u < 4; ++u) {
        if (!c[u].is_zero()) return {u, c[u].sign()};
    }
    throw std::logic_error("signed_unit: the zero quaternion");
}

Expr unit_symbol(std::size_t unit) {
    switch (unit) {
    case 1: return names::unit_i();
    case 2: return names::unit_j();
    case 3: return names::unit_k();
    default: return ex::num(1);
    }
}

// ±1, ±i⃗, ±j⃗, ±k⃗.
Expr signed_expression(const SignedUnit& u) {
    if (u.unit == 0) return ex::num(u.sign);
    return u.sign < 0 ? ex::neg(unit_symbol(u.unit)) : unit_symbol(u.unit);
}

// A factor of a product: a negative one in parentheses, (−j⃗).
Expr factor_expression(const SignedUnit& u) {
    return u.sign < 0 ? ex::paren(signed_expression(u)) : signed_expression(u);
}

// i⃗² = j⃗² = k⃗² = −1, i⃗j⃗ = k⃗, j⃗k⃗ = i⃗, k⃗i⃗ = j⃗, j⃗i⃗ = −k⃗, k⃗j⃗ = −i⃗, i⃗k⃗ = −j⃗: each from
// the product of quaternions itself, so the rules shown are the ones computed with.
Expr rules() {
    std::vector<Expr> items;
    std::vector<Expr> squares;
    for (std::size_t u = 1; u <= 3; ++u) squares.push_back(ex::power(unit_symbol(u), ex::num(2)));
    squares.push_back(ex::num(-1));
    items.push_back(ex::equals(std::move(squares)));
    const auto rule = [&](std::size_t a, std::size_t b) {
        items.push_back(ex::equals(
            {ex::product({unit_symbol(a), unit_symbol(b)}), signed_expression(signed_unit(basis(a) * basis(b)))}));
    };
    for (const auto& [a, b] : {std::pair<std::size_t, std::size_t>{1, 2}, {2, 3}, {3, 1}, {2, 1}, {3, 2}, {1, 3}}) rule(a, b);
    return ex::list(std::move(items));
}

} // namespace

void require_signed_units(const std::vector<Quaternion>& factors) {
    if (factors.empty()) throw MathError("units needs at least one unit");
    for (const Quaternion& f : factors) {
        int nonzero = 0;
        for (const Number& c : f.components()) {
            if (c.is_zero()) continue;
            ++nonzero;
            if (!(c.abs() == Number(1))) throw MathError("units multiplies only the units 1, i, j, k and their negatives");
        }
        if (nonzero != 1) throw MathError("units multiplies only the units 1, i, j, k and their negatives");
    }
}

Quaternion units_product(const std::vector<Quaternion>& factors) {
    require_signed_units(factors);
    Quaternion value = factors.front();
    for (std::size_t n = 1; n < factors.size(); ++n) value = value * factors[n];
    return value;
}

Expr units_expression(const std::vector<Quaternion>& factors) {
    if (factors.size() == 1) return signed_expression(signed_unit(factors.front()));
    std::vector<Expr> items;
    for (const Quaternion& f : factors) items.push_back(factor_expression(signed_unit(f)));
    return ex::product(std::move(items));
}

Solution solve_units(const std::vector<Quaternion>& factors) {
    require_signed_units(factors);
    const Expr whole = units_expression(factors);
    Solution s;
    s.given = whole;
    s.steps.push_back(step("units.rules", rules()));

    // The signs in front: (−j⃗)i⃗ = −(j⃗i⃗).
    int sign = 1;
    std::vector<Quaternion> unsigned_factors;
    for (const Quaternion& f : factors) {
        const SignedUnit u = signed_unit(f);
        sign *= u.sign;
        unsigned_factors.push_back(basis(u.unit));
    }
    const bool any_negative = unsigned_factors != factors;
    const Expr plain_product = units_expression(unsigned_factors);
    const Expr signed_plain = sign < 0 ? ex::neg(unsigned_factors.size() > 1 ? ex::paren(plain_product) : plain_product)
                                       : plain_product;
    if (any_negative) s.steps.push_back(step("units.signs", chain({whole, signed_plain})));

    // Left to right, one product a step: (k⃗)k⃗ … with the sign of the running product kept in front.
    Quaternion running = unsigned_factors.front();
    for (std::size_t n = 1; n < unsigned_factors.size(); ++n) {
        const SignedUnit r = signed_unit(running);
        const SignedUnit next = signed_unit(unsigned_factors[n]);
        const Quaternion positive = r.sign < 0 ? -running : running;
        const Quaternion rule_value = positive * unsigned_factors[n];
        running = running * unsigned_factors[n];
        std::vector<Expr> items{ex::product({factor_expression(r), unit_symbol(next.unit)})};
        if (r.sign < 0) {
            const Expr rule_product = ex::product({signed_expression({r.unit, 1}), unit_symbol(next.unit)});
            items.push_back(ex::neg(ex::paren(rule_product)));
            const SignedUnit rv = signed_unit(rule_value);
            if (rv.sign < 0) items.push_back(ex::neg(ex::paren(signed_expression(rv))));
        }
        items.push_back(signed_expression(signed_unit(running)));
        s.steps.push_back(step("units.multiply", chain(std::move(items))));
    }

    const Quaternion value = units_product(factors);
    std::vector<Expr> result{whole};
    if (any_negative) result.push_back(sign < 0 ? ex::neg(signed_expression(signed_unit(running)))
                                                : signed_expression(signed_unit(running)));
    result.push_back(signed_expression(signed_unit(value)));
    result.push_back(quaternion_literal(value));
    s.steps.push_back(step("units.result", chain(std::move(result))));
    s.answer = make_answer(AnswerShape::Quaternion, values_of(value), {},
                           named(whole, quaternion_literal(value)));
    return s;
}

} // namespace qtutor::solvers
