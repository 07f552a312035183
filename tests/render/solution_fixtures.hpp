#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/model/expr.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/catalog/phrase_source.hpp"

// Hand-built solutions of chapter examples and the phrases they use, so that
// the renderer tests do not depend on the solvers or on content/phrases.json.
namespace qtutor::testing {

inline const std::map<std::string, std::string, std::less<>>& fixture_phrases() {
    static const std::map<std::string, std::string, std::less<>> phrases{
        {"kind.norm", "Norm of a quaternion"},
        {"kind.product", "Product of two quaternions"},
        {"kind.angle", "Angle between two quaternions"},
        {"t.squares", "Add the squares of the four components"},
        {"t.length", "The length is the root of the norm"},
        {"t.formula", "Substitute the parts into the formula"},
        {"t.dot", "Dot product of the vector parts"},
        {"t.cross", "Cross product of the vector parts"},
        {"t.result", "Put the pieces together"},
        {"t.acos", "The angle is the inverse cosine of the dot product"},
        {"t.special", "Use *stars*, 50% & $5 with q₁ • q₂"},
        {"t.long", "A phrase long enough that it cannot fit on one line of eighty columns, so the text renderer has to wrap "
                   "it under itself"},
    };
    return phrases;
}

inline PhraseSource fixture_source() {
    return [](std::string_view key) -> std::optional<std::string> {
        const auto& phrases = fixture_phrases();
        const auto it = phrases.find(key);
        if (it == phrases.end()) return std::nullopt;
        return it->second;
    };
}

inline Expr num(std::int64_t v) { return ex::num(Number(v)); }
inline Expr q(std::string sub = {}) { return ex::sym("q", Decoration::None, std::move(sub)); }
inline Expr v(std::string sub) { return ex::sym("v", Decoration::Vec, std::move(sub)); }
inline Expr quat(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d) {
    return ex::quaternion({num(a), num(b), num(c), num(d)});
}

// Example 2.1: N([1, 0, 2, −3]) = 14, with a note.
inline Solution norm_solution() {
    Solution s;
    s.problem.kind = Kind::Norm;
    s.given = ex::equals({q(), quat(1, 0, 2, -3)});
    const auto sq = [](Expr e) { return ex::power(std::move(e), num(2)); };
    s.steps.push_back({"t.squares",
                       ex::equals({ex::apply(Function::N, q()), ex::sum({sq(num(1)), sq(num(0)), sq(num(2)), sq(ex::paren(num(-3)))}),
                                   ex::sum({num(1), num(0), num(4), num(9)}), num(14)}),
                       {}});
    s.answer = Answer{AnswerShape::Scalar, {Number(14)}, {NumberForm::Textbook}, ex::equals({ex::apply(Function::N, q()), num(14)})};
    s.notes.push_back({"t.length", ex::equals({ex::apply(Function::L, q()), ex::sqrt(ex::apply(Function::N, q())), ex::sqrt(num(14))}), {}});
    return s;
}

// Example 5.c.1 in short: the formula with the dot and cross product nested inside.
inline Solution product_solution() {
    Solution s;
    s.problem.kind = Kind::Product;
    s.given = ex::list({ex::equals({q("1"), quat(2, 1, 0, 1)}), ex::equals({q("2"), quat(3, 1, 2, 1)})});
    const Expr lhs = ex::product({q("1"), q("2")});
    const Expr dot = ex::product({v("1"), v("2")}, ProductStyle::Bullet);
    const Expr cross = ex::product({v("1"), v("2")}, ProductStyle::Cross);
    Step formula{"t.formula",
                 ex::equals({lhs, ex::quaternion({ex::sum({ex::product({ex::paren(num(2)), ex::paren(num(3))}), ex::neg(dot)}),
                                                  ex::sum({ex::product({num(2), v("2")}), ex::product({num(3), v("1")}), cross})})}),
                 {}};
    formula.substeps.push_back({"t.dot", ex::equals({dot, num(2)}), {}});
    formula.substeps.push_back({"t.cross", ex::equals({cross, ex::vector({num(-2), num(0), num(2)})}), {}});
    s.steps.push_back(std::move(formula));
    s.steps.push_back({"t.result", ex::equals({lhs, quat(4, 3, 4, 7)}), {}});
    s.answer = Answer{AnswerShape::Quaternion,
                      {Number(4), Number(3), Number(4), Number(7)},
                      {NumberForm::Textbook, NumberForm::Textbook, NumberForm::Textbook, NumberForm::Textbook},
                      ex::equals({lhs, quat(4, 3, 4, 7)})};
    return s;
}

// Example 7.1: θ = cos⁻¹(1/√6) ≈ 65.91°, an approximate answer.
inline Solution angle_solution() {
    Solution s;
    s.problem.kind = Kind::Angle;
    const Number value = Number::approximate(65.905157447889);
    const Expr theta = ex::sym("theta");
    const Expr acos = ex::apply(Function::Acos, ex::num(Exact::sqrt_of(6, Rational(1, 6)), NumberForm::RootInDenominator));
    s.steps.push_back({"t.acos", ex::chain({theta, acos, ex::degrees(ex::num(value))}, {Relation::Equals, Relation::Approx}), {}});
    s.answer = Answer{AnswerShape::Angle, {value}, {NumberForm::Textbook}, ex::chain({theta, ex::degrees(ex::num(value))}, {Relation::Approx})};
    return s;
}

} // namespace qtutor::testing
