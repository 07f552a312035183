#include "qtutor/core/expr.hpp"

#include <stdexcept>

namespace qtutor::ex {

namespace {

Expr make(ExprNode node) { return Expr(std::make_shared<const ExprNode>(std::move(node))); }

Expr with_children(ExprKind kind, std::vector<Expr> children) {
    ExprNode n;
    n.kind = kind;
    n.children = std::move(children);
    return make(std::move(n));
}

} // namespace

Expr num(const Number& value, NumberForm form) {
    ExprNode n;
    n.kind = ExprKind::Number;
    n.number = value;
    n.form = form;
    return make(std::move(n));
}

Expr sym(std::string base, Decoration decoration, std::string subscript, std::string superscript) {
    ExprNode n;
    n.kind = ExprKind::Symbol;
    n.symbol = Symbol{std::move(base), decoration, std::move(subscript), std::move(superscript)};
    return make(std::move(n));
}

Expr text(std::string words) {
    ExprNode n;
    n.kind = ExprKind::Text;
    n.text = std::move(words);
    return make(std::move(n));
}

Expr tuple(Bracket bracket, std::vector<Expr> items) {
    ExprNode n;
    n.kind = ExprKind::Tuple;
    n.bracket = bracket;
    n.children = std::move(items);
    return make(std::move(n));
}

Expr quaternion(std::vector<Expr> items) { return tuple(Bracket::Square, std::move(items)); }
Expr vector(std::vector<Expr> items) { return tuple(Bracket::Round, std::move(items)); }

Expr matrix(int rows, int columns, std::vector<Expr> cells) {
    if (static_cast<int>(cells.size()) != rows * columns) throw std::logic_error("matrix: wrong number of cells");
    ExprNode n;
    n.kind = ExprKind::Matrix;
    n.rows = rows;
    n.columns = columns;
    n.children = std::move(cells);
    return make(std::move(n));
}

Expr determinant(int rows, int columns, std::vector<Expr> cells, bool sign_row) {
    if (static_cast<int>(cells.size()) != rows * columns) throw std::logic_error("determinant: wrong number of cells");
    ExprNode n;
    n.kind = ExprKind::Matrix;
    n.rows = rows;
    n.columns = columns;
    n.bars = true;
    n.sign_row = sign_row;
    n.children = std::move(cells);
    return make(std::move(n));
}

Expr sum(std::vector<Expr> terms) { return with_children(ExprKind::Sum, std::move(terms)); }
Expr neg(Expr e) { return with_children(ExprKind::Negate, {std::move(e)}); }

Expr product(std::vector<Expr> factors, ProductStyle style) {
    ExprNode n;
    n.kind = ExprKind::Product;
    n.children = std::move(factors);
    n.product_style = style;
    return make(std::move(n));
}

Expr frac(Expr numerator, Expr denominator) {
    return with_children(ExprKind::Fraction, {std::move(numerator), std::move(denominator)});
}
Expr sqrt(Expr e) { return with_children(ExprKind::Sqrt, {std::move(e)}); }
Expr power(Expr base, Expr exponent) { return with_children(ExprKind::Power, {std::move(base), std::move(exponent)}); }

Expr apply(Function f, Expr argument) {
    ExprNode n;
    n.kind = ExprKind::Apply;
    n.function = f;
    n.children = {std::move(argument)};
    return make(std::move(n));
}

Expr paren(Expr e) { return with_children(ExprKind::Paren, {std::move(e)}); }
Expr degrees(Expr e) { return with_children(ExprKind::Degrees, {std::move(e)}); }
Expr norm(Expr e) { return with_children(ExprKind::Norm, {std::move(e)}); }
Expr abs(Expr e) { return with_children(ExprKind::Abs, {std::move(e)}); }

Expr chain(std::vector<Expr> items, std::vector<Relation> relations) {
    if (items.empty() || relations.size() + 1 != items.size()) throw std::logic_error("chain: relations do not fit");
    ExprNode n;
    n.kind = ExprKind::Chain;
    n.children = std::move(items);
    n.relations = std::move(relations);
    return make(std::move(n));
}

Expr equals(std::vector<Expr> items) {
    std::vector<Relation> relations(items.empty() ? 0 : items.size() - 1, Relation::Equals);
    return chain(std::move(items), std::move(relations));
}

Expr list(std::vector<Expr> items) { return with_children(ExprKind::List, std::move(items)); }

} // namespace qtutor::ex
