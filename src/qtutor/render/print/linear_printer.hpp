#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "qtutor/core/model/expr.hpp"
#include "qtutor/render/print/expr_printer.hpp"

namespace qtutor::detail {

// The tokens that make the one linear printer write Unicode or ASCII.
struct LinearTokens {
    std::string_view minus;     // "−" / "-"
    std::string_view dot;       // " · " / " * "
    std::string_view bullet;    // " • " / " . "
    std::string_view cross;     // " × " / " x "
    std::string_view equals;    // " = "
    std::string_view approx;    // " ≈ " / " ~= "
    std::string_view implies;   // " ⇒ " / " => "
    std::string_view arrow;     // " → " / " -> "
    std::string_view degree;    // "°" / " deg"
    std::string_view norm;      // "‖" / "||"
    std::string_view root;      // "√" / "sqrt"
    std::string_view times_root; // between a coefficient and its root: "" (2√3) / "*" (2*sqrt(3))
    std::string_view acos;      // "cos⁻¹" / "cos^-1"
    std::string_view tilde;     // after the base: U+0303 / "~"
    std::string_view hat;       // U+0302 / "^"
    std::string_view vec;       // U+20D7 / ""
    bool unicode = true;        // superscript and subscript characters, Greek letters, √ as a prefix
};

// √ · × • − ≈ ⇒ → ° ‖, superscript and subscript digits, combining accents, θ π.
const LinearTokens& unicode_tokens();
// sqrt() * x . - ~= => -> " deg" ||, ^2 _1, q~ v^, theta pi.
const LinearTokens& ascii_tokens();

// The expression on one line with the given tokens; e must not be empty.
std::string print_linear(const Expr& e, const LinearTokens& tokens, const PrintOptions& options);

// A Unicode superscript of text ("-1" → "⁻¹"), or nothing when a character has none.
std::optional<std::string> unicode_superscript(std::string_view text);
// A Unicode subscript of text ("12" → "₁₂", "n" → "ₙ"), or nothing when a character has none.
std::optional<std::string> unicode_subscript(std::string_view text);

} // namespace qtutor::detail
