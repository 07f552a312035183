#include "qtutor/core/model/expr.hpp"

#include <stdexcept>

namespace qtutor::ex {

namespace {

// A new node of the kind, filled in place: a node is large, and solvers make
// many, so it is neither built on the stack nor moved.
std::shared_ptr<ExprNode> node_of(ExprKind kind) {
    auto n = std::make_shared<ExprNode>();
    n->kind = kind;
    return n;
}

Expr with_children(ExprKind kind, std::vector<Expr> children) {
    auto n = node_of(kind);
    n->children = std::move(children);
    return Expr(std::move(n));
}

} // namespace

Expr num(const Number& value, NumberForm form) {
    auto n = node_of(ExprKind::Number);
    n->number = value;
    n->form = form;
    return Expr(std::move(n));
}

Expr sym(std::string base, Decoration decoration, std::string subscript, std::string superscript) {
    auto n = node_of(ExprKind::Symbol);
    n->symbol = Symbol{std::move(base), decoration, std::move(subscript), std::move(superscript)};
    return Expr(std::move(n));
}

Expr text(std::string words) {
    auto n = node_of(ExprKind::Text);
    n->text = std::move(words);
    return Expr(std::move(n));
}

Expr tuple(Bracket bracket, std::vector<Expr> items) {
    auto n = node_of(ExprKind::Tuple);
    n->bracket = bracket;
    n->children = std::move(items);
    return Expr(std::move(n));
}

Expr quaternion(std::vector<Expr> items) { return tuple(Bracket::Square, std::move(items)); }
Expr vector(std::vector<Expr> items) { return tuple(Bracket::Round, std::move(items)); }

Expr matrix(int rows, int columns, std::vector<Expr> cells) {
    if (static_cast<int>(cells.size()) != rows * columns) throw std::logic_error("matrix: wrong number of cells");
    auto n = node_of(ExprKind::Matrix);
    n->rows = rows;
    n->columns = columns;
    n->children = std::move(cells);
    return Expr(std::move(n));
}

Expr determinant(int rows, int columns, std::vector<Expr> cells, bool sign_row) {
    if (static_cast<int>(cells.size()) != rows * columns) throw std::logic_error("determinant: wrong number of cells");
    auto n = node_of(ExprKind::Matrix);
    n->rows = rows;
    n->columns = columns;
    n->bars = true;
    n->sign_row = sign_row;
    n->children = std::move(cells);
    return Expr(std::move(n));
}

Expr sum(std::vector<Expr> terms) { return with_children(ExprKind::Sum, std::move(terms)); }
Expr neg(Expr e) { return with_children(ExprKind::Negate, {std::move(e)}); }

Expr product(std::vector<Expr> factors, ProductStyle style) {
    auto n = node_of(ExprKind::Product);
    n->children = std::move(factors);
    n->product_style = style;
    return Expr(std::move(n));
}

Expr frac(Expr numerator, Expr denominator) {
    return with_children(ExprKind::Fraction, {std::move(numerator), std::move(denominator)});
}
Expr sqrt(Expr e) { return with_children(ExprKind::Sqrt, {std::move(e)}); }
Expr power(Expr base, Expr exponent) { return with_children(ExprKind::Power, {std::move(base), std::move(exponent)}); }

Expr apply(Function f, Expr argument) {
    auto n = node_of(ExprKind::Apply);
    n->function = f;
    n->children = {std::move(argument)};
    return Expr(std::move(n));
}

Expr paren(Expr e) { return with_children(ExprKind::Paren, {std::move(e)}); }
Expr degrees(Expr e) { return with_children(ExprKind::Degrees, {std::move(e)}); }
Expr norm(Expr e) { return with_children(ExprKind::Norm, {std::move(e)}); }
Expr abs(Expr e) { return with_children(ExprKind::Abs, {std::move(e)}); }

Expr chain(std::vector<Expr> items, std::vector<Relation> relations) {
    if (items.empty() || relations.size() + 1 != items.size()) throw std::logic_error("chain: relations do not fit");
    auto n = node_of(ExprKind::Chain);
    n->children = std::move(items);
    n->relations = std::move(relations);
    return Expr(std::move(n));
}

Expr equals(std::vector<Expr> items) {
    std::vector<Relation> relations(items.empty() ? 0 : items.size() - 1, Relation::Equals);
    return chain(std::move(items), std::move(relations));
}

Expr list(std::vector<Expr> items) { return with_children(ExprKind::List, std::move(items)); }

} // namespace qtutor::ex
