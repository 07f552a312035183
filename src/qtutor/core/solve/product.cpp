#include "qtutor/core/solve/product.hpp"

#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/dot.hpp"
#include "qtutor/core/solve/literals.hpp"
#include "qtutor/core/solve/names.hpp"

namespace qtutor::solvers {

namespace {

// |p q; r s| as a 2×2 determinant of number leaves.
Expr minor(const Number& p, const Number& q, const Number& r, const Number& s) {
    return ex::determinant(2, 2, {ex::num(p), ex::num(q), ex::num(r), ex::num(s)});
}

// (ps − qr) kept unevaluated, as (0 − 2): the two cofactor products as number leaves.
Expr cofactor_difference(const Number& p, const Number& q, const Number& r, const Number& s) {
    return ex::paren(ex::sum({ex::num(p * s), ex::neg(ex::num(q * r))}));
}

// e₀ i⃗ − e₁ j⃗ + e₂ k⃗, the expansion along the first row.
Expr expansion(const Expr& e0, const Expr& e1, const Expr& e2) {
    return ex::sum({ex::product({e0, names::unit_i()}), ex::neg(ex::product({e1, names::unit_j()})),
                    ex::product({e2, names::unit_k()})});
}

} // namespace

Step cross_step(const Vec3& v1, const Vec3& v2, const Expr& name1, const Expr& name2) {
    const auto& [x1, y1, z1] = v1;
    const auto& [x2, y2, z2] = v2;
    const Expr determinant = ex::determinant(
        3, 3,
        {names::unit_i(), names::unit_j(), names::unit_k(), ex::num(x1), ex::num(y1), ex::num(z1), ex::num(x2),
         ex::num(y2), ex::num(z2)},
        true);
    const Vec3 c = cross(v1, v2);
    return step("product.cross",
                chain({names::cross(name1, name2), determinant,
                       expansion(minor(y1, z1, y2, z2), minor(x1, z1, x2, z2), minor(x1, y1, x2, y2)),
                       expansion(cofactor_difference(y1, z1, y2, z2), cofactor_difference(x1, z1, x2, z2),
                                 cofactor_difference(x1, y1, x2, y2)),
                       ijk_form(c), vector_literal(c)}));
}

ProductWork product_steps(const Quaternion& a, const Quaternion& b, const Expr& lhs) {
    const Expr a1 = names::scalar("a", "1");
    const Expr a2 = names::scalar("a", "2");
    const Expr v1 = names::arrow("v", "1");
    const Expr v2 = names::arrow("v", "2");
    const Vec3 u1 = a.vector();
    const Vec3 u2 = b.vector();
    const Number w = a.w * b.w;
    const Number d = dot(u1, u2);
    const Vec3 c = cross(u1, u2);
    const Vec3 scaled2 = a.w * u2;
    const Vec3 scaled1 = b.w * u1;

    // [first, a₁v⃗₂ + a₂v⃗₁ + v⃗₁×v⃗₂] for a given first component and coefficient pair.
    const auto formula_with = [&](const Expr& first, const Expr& c1, const Expr& c2) {
        return ex::quaternion({first, ex::sum({c1, c2, names::cross(v1, v2)})});
    };
    const Expr symbolic = formula_with(ex::sum({ex::product({a1, a2}), ex::neg(names::dot(v1, v2))}),
                                       ex::product({a1, v2}), ex::product({a2, v1}));
    const Expr evaluated_first = ex::sum({ex::num(w), ex::neg(names::dot(v1, v2))});
    const Expr evaluated = formula_with(evaluated_first, scaled(a.w, v2), scaled(b.w, v1));

    ProductWork work;
    work.value = a * b;

    work.steps.push_back(step(
        "product.formula",
        ex::equals({lhs,
                    ex::product({ex::quaternion({a1, names::scalar("x", "1"), names::scalar("y", "1"),
                                                 names::scalar("z", "1")}),
                                 ex::quaternion({a2, names::scalar("x", "2"), names::scalar("y", "2"),
                                                 names::scalar("z", "2")})}),
                    ex::product({ex::quaternion({a1, v1}), ex::quaternion({a2, v2})}), symbolic})));

    work.steps.push_back(step("product.parts",
                              ex::list({named(a1, ex::num(a.w)), named(v1, vector_literal(u1)),
                                        named(a2, ex::num(b.w)), named(v2, vector_literal(u2))})));

    // The chapter computes a₂v⃗₁ first, then a₁v⃗₂, then the dot and the cross product.
    std::vector<Step> pieces;
    pieces.push_back(step("product.scale",
                          ex::list({chain({scaled(b.w, v1), times(b.w, vector_literal(u1)), vector_literal(scaled1)}),
                                    chain({scaled(a.w, v2), times(a.w, vector_literal(u2)), vector_literal(scaled2)})})));
    const DotWork dot_work =
        dot_chain(names::dot(v1, v2), DotOperand{vector_literal(u1), values_of(u1), {}},
                  DotOperand{vector_literal(u2), values_of(u2), {}}, false);
    pieces.push_back(step("product.dot", dot_work.math));
    pieces.push_back(cross_step(u1, u2, v1, v2));

    work.steps.push_back(step(
        "product.substitute",
        chain({lhs, ex::product({ex::quaternion({ex::num(a.w), v1}), ex::quaternion({ex::num(b.w), v2})}),
               formula_with(ex::sum({ex::product({paren_num(a.w), paren_num(b.w)}), ex::neg(names::dot(v1, v2))}),
                            scaled(a.w, v2), scaled(b.w, v1)),
               evaluated}),
        std::move(pieces)));

    work.steps.push_back(step(
        "product.result",
        chain({lhs, evaluated,
               ex::quaternion({ex::sum({ex::num(w), ex::neg(ex::num(d))}),
                               ex::sum({vector_literal(scaled2), vector_literal(scaled1), vector_literal(c)})}),
               quaternion_literal(work.value)})));
    return work;
}

Solution solve_product(const Quaternion& q1, const Quaternion& q2) {
    const Expr lhs = ex::product({names::q("1"), names::q("2")});
    ProductWork work = product_steps(q1, q2, lhs);
    Solution s;
    s.given = ex::list({given_quaternion(names::q("1"), q1), given_quaternion(names::q("2"), q2)});
    s.steps = std::move(work.steps);
    s.answer = make_answer(AnswerShape::Quaternion, values_of(work.value), {}, named(lhs, quaternion_literal(work.value)));
    return s;
}

} // namespace qtutor::solvers
