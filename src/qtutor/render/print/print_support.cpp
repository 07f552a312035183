#include "qtutor/render/print/print_support.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace qtutor::detail {

namespace {

constexpr std::array<GreekLetter, 5> greek_letters{{
    {"theta", "\u03B8", "\\theta"},
    {"phi", "\u03C6", "\\phi"},
    {"alpha", "\u03B1", "\\alpha"},
    {"beta", "\u03B2", "\\beta"},
    {"pi", "\u03C0", "\\pi"},
}};

} // namespace

const GreekLetter* greek_letter(std::string_view base) {
    for (const auto& letter : greek_letters) {
        if (letter.name == base) return &letter;
    }
    return nullptr;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

const Expr& child(const ExprNode& node, std::size_t i) {
    if (i >= node.children.size() || !node.children[i]) {
        throw std::logic_error("expression tree: a node lacks its operand " + std::to_string(i));
    }
    return node.children[i];
}

bool is_negative_number(const Expr& e) { return e && e->kind == ExprKind::Number && e->number.sign() < 0; }

Expr negated_number(const Expr& e) { return ex::num(-e->number, e->form); }

std::optional<std::int64_t> integer_exponent(const Expr& e) {
    if (!e) return std::nullopt;
    if (e->kind == ExprKind::Negate && !e->children.empty()) {
        if (auto inner = integer_exponent(e->children[0])) return -*inner;
        return std::nullopt;
    }
    if (e->kind != ExprKind::Number || !e->number.is_exact() || !e->number.exact().is_rational()) return std::nullopt;
    const Rational r = e->number.exact().rational();
    if (!r.is_integer()) return std::nullopt;
    return r.num();
}

bool is_prose(const ExprNode& product) {
    return product.kind == ExprKind::Product && product.product_style == ProductStyle::Implicit &&
           std::any_of(product.children.begin(), product.children.end(),
                       [](const Expr& f) { return f && f->kind == ExprKind::Text; });
}

std::optional<Expr> numerator_magnitude(const Expr& numerator) {
    if (is_negative_number(numerator)) return negated_number(numerator);
    if (numerator && numerator->kind == ExprKind::Negate) return child(numerator.node(), 0);
    return std::nullopt;
}

std::optional<Expr> subtracted_magnitude(const Expr& term) {
    if (!term) return std::nullopt;
    if (auto magnitude = numerator_magnitude(term)) return magnitude;
    const ExprNode& node = term.node();
    if (node.kind == ExprKind::Product && !node.children.empty() && !is_prose(node)) {
        if (auto first = numerator_magnitude(node.children[0])) {
            std::vector<Expr> factors = node.children;
            factors[0] = *first;
            return ex::product(std::move(factors), node.product_style);
        }
    }
    if (node.kind == ExprKind::Fraction && node.children.size() == 2) {
        if (auto top = numerator_magnitude(node.children[0])) return ex::frac(*top, node.children[1]);
    }
    return std::nullopt;
}

} // namespace qtutor::detail
