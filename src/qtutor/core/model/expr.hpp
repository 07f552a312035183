#pragma once

#include <memory>
#include <string>
#include <vector>

#include "qtutor/core/math/number.hpp"

namespace qtutor {

// How a number leaf is written. The value never depends on it; the printers do.
enum class NumberForm {
    Textbook,          // reduced fractions, simplified roots, rationalized: 1/3, √2/2, (√6 + √2)/4
    RootInDenominator, // the chapter's form after dividing by a root: 1/√7, 2/(3√6); the
                       // printers fall back to Textbook with the rationalize option
};

// A name in the mathematics: q, q₁, q̃, v⃗₁, v̂, θ, i⃗. `base` is an identifier
// the printers map (theta → θ / \theta, pi → π / \pi); others print as written.
enum class Decoration { None, Tilde, Vec, Hat };
struct Symbol {
    std::string base;
    Decoration decoration = Decoration::None;
    std::string subscript;   // "1", "2", "n", "v'" ... empty for none
    std::string superscript; // "-1", "2" ... empty for none
};

// Brackets of a tuple: [w, x, y, z] (quaternions), (x, y, z) (vectors, points).
enum class Bracket { Square, Round };
// The relation between two neighbours of a chain: a = b ≈ c ⇒ d → e.
enum class Relation { Equals, Approx, Implies, Arrow };
// How the factors of a product are joined: 2v⃗₂ and (2)(3) are Implicit.
enum class ProductStyle { Implicit, Dot, Bullet, Cross };
// Functions by name; printers know how to write each one.
enum class Function { Cos, Sin, Acos, N, L, Skew, Exp };

enum class ExprKind {
    Number,      // number, form
    Symbol,      // symbol
    Text,        // text: a word between formulas ("and", "with")
    Tuple,       // bracket, children
    Matrix,      // rows × columns of children (row-major); bars → determinant
    Sum,         // children; a Negate child or a negative number leaf is written with −
    Negate,      // children[0]
    Product,     // children, product_style
    Fraction,    // children[0] over children[1]
    Sqrt,        // children[0]
    Power,       // children[0] to the children[1]
    Apply,       // function of children[0]
    Paren,       // children[0] in parentheses
    Degrees,     // children[0] followed by °
    Norm,        // ‖children[0]‖
    Abs,         // |children[0]|
    Chain,       // children with relations[i] between children[i] and children[i + 1]
    List,        // children separated by commas: "3v⃗₁ = (3,0,3), 2v⃗₂ = (2,4,2)"
};

struct ExprNode;

// An immutable node of the math expression tree, shared by value. Solvers build
// trees; printers in render/ walk them. No text of any output format is stored.
class Expr {
public:
    Expr() = default;
    explicit Expr(std::shared_ptr<const ExprNode> node) : m_node(std::move(node)) {}

    const ExprNode& node() const { return *m_node; }
    const ExprNode* operator->() const { return m_node.get(); }
    explicit operator bool() const { return m_node != nullptr; }

private:
    std::shared_ptr<const ExprNode> m_node;
};

struct ExprNode {
    ExprKind kind = ExprKind::Text;
    std::vector<Expr> children;
    Number number;
    NumberForm form = NumberForm::Textbook;
    Symbol symbol;
    std::string text;
    Bracket bracket = Bracket::Square;
    int rows = 0;
    int columns = 0;
    bool bars = false;     // Matrix: |…| (determinant) instead of […]
    bool sign_row = false; // Matrix: a last row of cofactor signs + − + under an i j k determinant
    ProductStyle product_style = ProductStyle::Implicit;
    Function function = Function::Cos;
    std::vector<Relation> relations;
};

// Builders: the vocabulary solvers speak.
namespace ex {

Expr num(const Number& n, NumberForm form = NumberForm::Textbook);
Expr sym(std::string base, Decoration decoration = Decoration::None, std::string subscript = {},
         std::string superscript = {});
Expr text(std::string words);
Expr tuple(Bracket bracket, std::vector<Expr> items);
Expr quaternion(std::vector<Expr> items); // [a, b, c, d] or [a, v⃗]
Expr vector(std::vector<Expr> items);     // (x, y, z)
Expr matrix(int rows, int columns, std::vector<Expr> cells);
Expr determinant(int rows, int columns, std::vector<Expr> cells, bool sign_row = false);
Expr sum(std::vector<Expr> terms);
Expr neg(Expr e);
Expr product(std::vector<Expr> factors, ProductStyle style = ProductStyle::Implicit);
Expr frac(Expr numerator, Expr denominator);
Expr sqrt(Expr e);
Expr power(Expr base, Expr exponent);
Expr apply(Function f, Expr argument);
Expr paren(Expr e);
Expr degrees(Expr e);
Expr norm(Expr e);
Expr abs(Expr e);
// a = b = c ...: relations.size() must be items.size() − 1.
Expr chain(std::vector<Expr> items, std::vector<Relation> relations);
Expr equals(std::vector<Expr> items); // a chain of = only
Expr list(std::vector<Expr> items);

} // namespace ex

} // namespace qtutor
