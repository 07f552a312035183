#include "qtutor/core/solve/literals.hpp"

#include <array>

#include "qtutor/core/solve/names.hpp"

namespace qtutor::solvers {

namespace {

NumberForm form_at(const Forms& forms, std::size_t i) { return i < forms.size() ? forms[i] : NumberForm::Textbook; }

template <std::size_t N>
std::vector<Expr> leaves(const std::array<Number, N>& values, const Forms& forms) {
    std::vector<Expr> items;
    for (std::size_t i = 0; i < N; ++i) items.push_back(ex::num(values[i], form_at(forms, i)));
    return items;
}

} // namespace

bool is_integer(const Number& n) {
    return n.is_exact() && n.exact().is_rational() && n.exact().rational().is_integer();
}

NumberForm root_form(const Number& n) {
    if (!n.is_exact()) return NumberForm::Textbook;
    const auto& terms = n.exact().terms();
    if (terms.size() != 1 || terms[0].radicand == 1) return NumberForm::Textbook;
    return NumberForm::RootInDenominator;
}

NumberForm guessed_form(const Number& n) {
    if (root_form(n) != NumberForm::RootInDenominator) return NumberForm::Textbook;
    const SurdTerm& term = n.exact().terms()[0];
    // r·√s reads as k/√s with an integer k exactly when r·s is an integer.
    if (term.coefficient.is_integer()) return NumberForm::Textbook;
    if (!(term.coefficient * Rational(term.radicand)).is_integer()) return NumberForm::Textbook;
    // The chapter always writes cos 45° = sin 45° as √2/2.
    if (term.radicand == 2 && term.coefficient.abs() == Rational(1, 2)) return NumberForm::Textbook;
    return NumberForm::RootInDenominator;
}

Forms guessed_forms(const std::vector<Number>& values) {
    Forms forms;
    for (const auto& v : values) forms.push_back(guessed_form(v));
    return forms;
}

Expr paren_num(const Number& n, NumberForm form) { return ex::paren(ex::num(n, form)); }

Expr coefficient(const Number& n, NumberForm form) { return is_integer(n) ? ex::num(n, form) : paren_num(n, form); }

Expr squared(const Number& n, NumberForm form) {
    const bool bare = is_integer(n) && n.sign() >= 0;
    return ex::power(bare ? ex::num(n, form) : paren_num(n, form), ex::num(2));
}

Expr scaled(const Number& c, const Expr& e, NumberForm form) {
    if (c == Number(1)) return e;
    if (c == Number(-1)) return ex::neg(e);
    if (c.sign() < 0) return ex::neg(ex::product({coefficient(-c, form), e}));
    return ex::product({coefficient(c, form), e});
}

Expr times(const Number& c, const Expr& e, NumberForm form) { return ex::product({coefficient(c, form), e}); }

Expr quaternion_literal(const Quaternion& q, const Forms& forms) { return ex::quaternion(leaves(q.components(), forms)); }

Expr vector_literal(const Vec3& v, const Forms& forms) { return ex::vector(leaves(v.components(), forms)); }

Expr matrix_literal(const Matrix3& m, const Forms& forms) {
    std::vector<Expr> cells;
    for (std::size_t i = 0; i < 9; ++i) cells.push_back(ex::num(m.rows[i / 3][i % 3], form_at(forms, i)));
    return ex::matrix(3, 3, std::move(cells));
}

Expr ijk_form(const Number& real, const Vec3& v) {
    std::vector<Expr> terms;
    if (!real.is_zero()) terms.push_back(ex::num(real));
    const std::array<Expr, 3> units{names::unit_i(), names::unit_j(), names::unit_k()};
    const auto c = v.components();
    for (std::size_t i = 0; i < 3; ++i) {
        if (!c[i].is_zero()) terms.push_back(scaled(c[i], units[i]));
    }
    if (terms.empty()) return ex::num(0);
    if (terms.size() == 1) return terms.front();
    return ex::sum(std::move(terms));
}

Expr ijk_form(const Vec3& v) { return ijk_form(Number(0), v); }

std::vector<Expr> root_items(const Number& square, const Number& root) {
    std::vector<Expr> items{ex::sqrt(ex::num(square))};
    bool same = false;
    if (root.is_exact() && is_integer(square) && root.exact().terms().size() == 1) {
        const SurdTerm& t = root.exact().terms()[0];
        same = t.coefficient == Rational(1) && t.radicand > 1 && Rational(t.radicand) == square.exact().rational();
    }
    if (!same) items.push_back(ex::num(root));
    return items;
}

bool has_approximation(const Expr& e) {
    if (!e) return false;
    const ExprNode& n = e.node();
    if (n.kind == ExprKind::Number && !n.number.is_exact()) return true;
    for (const auto& child : n.children) {
        if (has_approximation(child)) return true;
    }
    return false;
}

Relation link_to(const Expr& next) { return has_approximation(next) ? Relation::Approx : Relation::Equals; }

Expr chain(std::vector<Expr> items) {
    std::vector<Relation> relations;
    for (std::size_t i = 1; i < items.size(); ++i) relations.push_back(link_to(items[i]));
    return ex::chain(std::move(items), std::move(relations));
}

} // namespace qtutor::solvers
