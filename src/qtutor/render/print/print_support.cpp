#include "qtutor/render/print/print_support.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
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

// When a piece needs parentheses: never, always, unless it is the first factor
// of its product, unless it is the last.
enum class Wrap : std::uint8_t { No, Yes, NotFirst, NotLast };

constexpr std::size_t form_count = static_cast<std::size_t>(Form::Word) + 1;

// One printer's rule for one place: for a piece that begins with its own minus
// sign, and for each form (in the order of Form).
struct Column {
    Wrap negative;
    std::array<Wrap, form_count> forms;
};

struct PlaceRule {
    Place place;
    Column linear;
    Column latex;
};

constexpr Wrap N = Wrap::No;
constexpr Wrap Y = Wrap::Yes;
constexpr Wrap F = Wrap::NotFirst;
constexpr Wrap L = Wrap::NotLast;

// One row per place, in Place order. LaTeX needs fewer: \frac{}{} and \sqrt{} group
// by braces, and 2\sqrt{3} or \frac{1}{2} next to a factor cannot be misread.
// The ASCII printer writes sqrt(x) and never asks about a radicand.
constexpr std::array<PlaceRule, 10> parens_table{{
    //                      minus  Atom Root Coef Slash Power Impl Expl Neg Sum Rel Word
    {Place::PowerBase,      {Y,   {N,   Y,   Y,   Y,    Y,    Y,   Y,   Y,  Y,  Y,  Y}},
                            {Y,   {N,   Y,   Y,   Y,    Y,    Y,   Y,   Y,  Y,  Y,  Y}}},
    {Place::Radicand,       {Y,   {N,   Y,   Y,   Y,    Y,    Y,   Y,   Y,  Y,  Y,  Y}},
                            {N,   {N,   N,   N,   N,    N,    N,   N,   N,  N,  N,  N}}},
    {Place::ImplicitFactor, {F,   {N,   L,   Y,   Y,    N,    N,   Y,   F,  Y,  Y,  N}},
                            {F,   {N,   N,   N,   N,    N,    N,   Y,   F,  Y,  Y,  N}}},
    {Place::ExplicitFactor, {F,   {N,   N,   N,   Y,    N,    N,   Y,   F,  Y,  Y,  N}},
                            {F,   {N,   N,   N,   N,    N,    N,   Y,   F,  Y,  Y,  N}}},
    {Place::Numerator,      {Y,   {N,   N,   N,   Y,    N,    N,   Y,   Y,  Y,  Y,  Y}},
                            {N,   {N,   N,   N,   N,    N,    N,   N,   N,  N,  N,  N}}},
    {Place::Denominator,    {Y,   {N,   N,   Y,   Y,    N,    Y,   Y,   Y,  Y,  Y,  Y}},
                            {N,   {N,   N,   N,   N,    N,    N,   N,   N,  N,  N,  N}}},
    {Place::NegateOperand,  {Y,   {N,   N,   N,   N,    N,    N,   N,   Y,  Y,  Y,  N}},
                            {Y,   {N,   N,   N,   N,    N,    N,   N,   Y,  Y,  Y,  N}}},
    {Place::FirstTerm,      {N,   {N,   N,   N,   N,    N,    N,   N,   N,  N,  Y,  N}},
                            {N,   {N,   N,   N,   N,    N,    N,   N,   N,  N,  Y,  N}}},
    {Place::AddedTerm,      {Y,   {N,   N,   N,   N,    N,    N,   N,   N,  N,  Y,  N}},
                            {Y,   {N,   N,   N,   N,    N,    N,   N,   N,  N,  Y,  N}}},
    {Place::DegreesValue,   {N,   {N,   Y,   Y,   Y,    Y,    Y,   Y,   Y,  Y,  Y,  Y}},
                            {N,   {N,   Y,   Y,   Y,    Y,    Y,   Y,   Y,  Y,  Y,  Y}}},
}};

constexpr bool rows_in_place_order() {
    for (std::size_t i = 0; i < parens_table.size(); ++i) {
        if (parens_table[i].place != static_cast<Place>(i)) return false;
    }
    return parens_table.size() == static_cast<std::size_t>(Place::DegreesValue) + 1;
}
static_assert(rows_in_place_order(), "parens_table needs one row per Place, in Place order");

bool applies(Wrap wrap, bool first, bool last) {
    switch (wrap) {
    case Wrap::No: return false;
    case Wrap::Yes: return true;
    case Wrap::NotFirst: return !first;
    case Wrap::NotLast: return !last;
    }
    return false;
}

} // namespace

bool needs_parens(const Piece& piece, Place place, Printer printer, bool first, bool last) {
    const PlaceRule& row = parens_table[static_cast<std::size_t>(place)];
    const Column& column = printer == Printer::Linear ? row.linear : row.latex;
    return (piece.negative && applies(column.negative, first, last)) ||
           applies(column.forms[static_cast<std::size_t>(piece.form)], first, last);
}

std::string in_parens(const std::string& text) { return "(" + text + ")"; }

std::string parenthesize(const Piece& piece, Place place, Printer printer) {
    return needs_parens(piece, place, printer) ? in_parens(piece.text) : piece.text;
}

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
    return r.num().to_int64();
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
