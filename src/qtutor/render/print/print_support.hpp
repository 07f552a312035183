#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "qtutor/core/model/expr.hpp"

namespace qtutor::detail {

// What a printed piece looks like from outside, which decides where its
// parent needs parentheses. The two printers assign forms their own way.
enum class Form {
    Atom,        // 3, q₁, cos(θ), (1, 0, 1), [2, v⃗₁], ‖v⃗‖
    Root,        // √2, √N(q): a prefix root (Unicode and LaTeX)
    Coefficient, // 2√3: a number times a root (also "45 deg" in ASCII)
    Slash,       // 1/3, √2/2, q/L(q) (\frac in LaTeX)
    Power,       // 1², q⁻¹, e^(…)
    Implicit,    // 2v⃗₂, (2)(3)
    Explicit,    // v⃗₁ · v⃗₂, v⃗₁ × v⃗₂
    Negated,     // −x
    Sum,         // a + b, 2 + √3
    Relation,    // a = b, lists, sentences with words
    Word,        // a Text node: "and"
};

// A printed subexpression and what its parent needs to know about it.
struct Piece {
    std::string text;
    Form form = Form::Atom;
    bool negative = false;    // the text begins with a minus sign
    bool starts_word = false; // begins with a function name or words: juxtaposition needs a space
    bool ends_word = false;   // ends with words
};

// Where a piece is printed, as the table of parentheses knows it.
enum class Place {
    PowerBase,      // x in x², (1 + i)⁻¹
    Radicand,       // x in √x
    ImplicitFactor, // a factor of 2v⃗, (1/2)v̂
    ExplicitFactor, // a factor of a · b, a × b
    Numerator,      // a in a/b
    Denominator,    // b in a/b
    NegateOperand,  // x in −x, and a term after " − " in a sum
    FirstTerm,      // the first term of a sum
    AddedTerm,      // a term after " + "
    DegreesValue,   // x in x°
};

// The columns of the table: the linear printer (Unicode and ASCII) and LaTeX,
// whose braces group fractions and roots without parentheses.
enum class Printer { Linear, Latex };

// Whether a piece needs parentheses in a place, from the one table in
// print_support.cpp. first and last say where a factor stands in its product.
bool needs_parens(const Piece& piece, Place place, Printer printer, bool first = false, bool last = false);

// "(text)".
std::string in_parens(const std::string& text);

// The piece's text, in parentheses when needs_parens says so.
std::string parenthesize(const Piece& piece, Place place, Printer printer);

// A symbol base both printers write as a Greek letter: theta → θ / \theta.
struct GreekLetter {
    std::string_view name;
    std::string_view unicode;
    std::string_view latex;
};

// The Greek letter a symbol base names, or nullptr for a base printed as written.
const GreekLetter* greek_letter(std::string_view base);

// ASCII digits and letters (never the locale's).
bool is_digit(char c);
bool is_letter(char c);

// The i-th child of a node; throws std::logic_error when the tree lacks it.
const Expr& child(const ExprNode& node, std::size_t i);

// A number leaf with a value below zero.
bool is_negative_number(const Expr& e);
// The same leaf (same form) with the opposite sign; e must be a number leaf.
Expr negated_number(const Expr& e);

// The exponent as an integer, when it is an exact integer leaf or the negation of one.
std::optional<std::int64_t> integer_exponent(const Expr& e);

// Whether an implicit product is a sentence: one of its factors is a Text node.
bool is_prose(const ExprNode& product);

// For a term that carries its own minus sign (−3, −x, −2k⃗, −2/10), what is
// left after the sign, so that a sum can write " − 2k⃗"; nothing otherwise.
std::optional<Expr> subtracted_magnitude(const Expr& term);

// For a fraction's numerator that carries its own sign (a number or a Negate),
// what is left after the sign, so that the sign goes in front: −2/10.
std::optional<Expr> numerator_magnitude(const Expr& numerator);

} // namespace qtutor::detail
