#include "qtutor/render/print/linear_printer.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "qtutor/render/print/number_layout.hpp"
#include "qtutor/render/print/print_support.hpp"

namespace qtutor::detail {

namespace {

constexpr LinearTokens unicode_table{
    "\u2212", " \u00B7 ", " \u2022 ", " \u00D7 ", " = ", " \u2248 ", " \u21D2 ", " \u2192 ", "\u00B0", "\u2016",
    "\u221A", "", "cos\u207B\u00B9", "\u0303", "\u0302", "\u20D7", true,
};

constexpr LinearTokens ascii_table{
    "-", " * ", " . ", " x ", " = ", " ~= ", " => ", " -> ", " deg", "||", "sqrt", "*", "cos^-1", "~", "^", "", false,
};

struct ScriptChar {
    char ascii;
    std::string_view script;
};

constexpr std::array<ScriptChar, 17> superscripts{{
    {'0', "\u2070"}, {'1', "\u00B9"}, {'2', "\u00B2"}, {'3', "\u00B3"}, {'4', "\u2074"}, {'5', "\u2075"},
    {'6', "\u2076"}, {'7', "\u2077"}, {'8', "\u2078"}, {'9', "\u2079"}, {'-', "\u207B"}, {'+', "\u207A"},
    {'n', "\u207F"}, {'(', "\u207D"}, {')', "\u207E"}, {'T', "\u1D40"}, {'=', "\u207C"},
}};

constexpr std::array<ScriptChar, 16> subscripts{{
    {'0', "\u2080"}, {'1', "\u2081"}, {'2', "\u2082"}, {'3', "\u2083"}, {'4', "\u2084"}, {'5', "\u2085"},
    {'6', "\u2086"}, {'7', "\u2087"}, {'8', "\u2088"}, {'9', "\u2089"}, {'-', "\u208B"}, {'+', "\u208A"},
    {'n', "\u2099"}, {'(', "\u208D"}, {')', "\u208E"}, {'=', "\u208C"},
}};

template <std::size_t N>
std::optional<std::string> map_script(std::string_view text, const std::array<ScriptChar, N>& table) {
    std::string out;
    for (char c : text) {
        const auto* it = std::find_if(table.begin(), table.end(), [c](const ScriptChar& s) { return s.ascii == c; });
        if (it == table.end()) return std::nullopt;
        out += it->script;
    }
    return out;
}

bool is_alnum(char c) { return is_digit(c) || is_letter(c); }

class LinearPrinter {
public:
    LinearPrinter(const LinearTokens& tokens, const PrintOptions& options) : m_tokens(tokens), m_options(options) {}

    Piece print(const Expr& e) {
        if (!e) throw std::logic_error("expression tree: empty node");
        const ExprNode& node = e.node();
        switch (node.kind) {
        case ExprKind::Number: return number(node.number, node.form);
        case ExprKind::Symbol: return symbol(node.symbol);
        case ExprKind::Text: return {node.text, Form::Word, false, true, true};
        case ExprKind::Tuple: return tuple(node);
        case ExprKind::Matrix: return matrix(node);
        case ExprKind::Sum: return sum(node);
        case ExprKind::Negate: return negate(node);
        case ExprKind::Product: return product(node);
        case ExprKind::Fraction: return fraction(node);
        case ExprKind::Sqrt: return root(node);
        case ExprKind::Power: return power(node);
        case ExprKind::Apply: return apply(node);
        case ExprKind::Paren: return {in_parens(print(child(node, 0)).text)};
        case ExprKind::Degrees: return degrees(node);
        case ExprKind::Norm: return {std::string(m_tokens.norm) + print(child(node, 0)).text + std::string(m_tokens.norm)};
        case ExprKind::Abs: return {"|" + print(child(node, 0)).text + "|"};
        case ExprKind::Chain: return chain(node);
        case ExprKind::List: return {join(node.children, ", "), Form::Relation};
        }
        throw std::logic_error("expression tree: unknown node kind");
    }

private:
    std::string minus() const { return std::string(m_tokens.minus); }

    std::string join(const std::vector<Expr>& items, std::string_view separator) {
        std::string out;
        for (std::size_t i = 0; i < items.size(); ++i) {
            if (i > 0) out += separator;
            out += print(items[i]).text;
        }
        return out;
    }

    std::string root_of(const Integer& radicand) const {
        if (m_tokens.unicode) return std::string(m_tokens.root) + radicand.to_string();
        return std::string(m_tokens.root) + "(" + radicand.to_string() + ")";
    }

    // c√s with c = 1 written as √s alone.
    std::string surd(const Integer& coefficient, const Integer& radicand) const {
        if (radicand == 1) return coefficient.to_string();
        if (coefficient == 1) return root_of(radicand);
        return coefficient.to_string() + std::string(m_tokens.times_root) + root_of(radicand);
    }

    Piece number(const Number& n, NumberForm form) {
        if (const auto integer = exact_integer(n)) {
            Piece piece;
            piece.negative = *integer < 0;
            piece.text = piece.negative ? minus() + std::to_string(-*integer) : std::to_string(*integer);
            return piece;
        }
        const NumberLayout layout = layout_number(n, form, m_options, m_degrees_depth > 0);
        Piece piece;
        piece.negative = layout.negative;
        const std::string sign = layout.negative ? minus() : "";
        if (!layout.decimal.empty()) {
            piece.text = sign + layout.decimal;
            return piece;
        }
        if (layout.denominator_radicand > 1) {
            const std::string below = surd(layout.denominator, layout.denominator_radicand);
            piece.text = sign + layout.numerator[0].coefficient.to_string() + "/" +
                         (layout.denominator == 1 ? below : in_parens(below));
            piece.form = Form::Slash;
            return piece;
        }
        std::string top;
        for (std::size_t i = 0; i < layout.numerator.size(); ++i) {
            const auto& term = layout.numerator[i];
            if (i > 0) top += term.minus ? " " + minus() + " " : " + ";
            top += surd(term.coefficient, term.radicand);
        }
        if (layout.denominator > 1) {
            piece.text = sign + (layout.numerator.size() > 1 ? in_parens(top) : top) + "/" + layout.denominator.to_string();
            piece.form = Form::Slash;
        } else {
            piece.text = sign + top;
            if (layout.numerator.size() > 1) {
                piece.form = Form::Sum;
            } else if (layout.numerator[0].radicand > 1) {
                piece.form = layout.numerator[0].coefficient == 1 ? (m_tokens.unicode ? Form::Root : Form::Atom)
                                                                  : Form::Coefficient;
                piece.starts_word = !m_tokens.unicode && layout.numerator[0].coefficient == 1;
            }
        }
        return piece;
    }

    Piece symbol(const Symbol& s) {
        Piece piece;
        const GreekLetter* letter = greek_letter(s.base);
        piece.text = letter == nullptr || !m_tokens.unicode ? s.base : std::string(letter->unicode);
        switch (s.decoration) {
        case Decoration::None: break;
        case Decoration::Tilde: piece.text += m_tokens.tilde; break;
        case Decoration::Hat: piece.text += m_tokens.hat; break;
        case Decoration::Vec: piece.text += m_tokens.vec; break;
        }
        if (!s.subscript.empty()) {
            const auto script = m_tokens.unicode ? unicode_subscript(s.subscript) : std::nullopt;
            piece.text += script ? *script : "_" + s.subscript;
        }
        if (!s.superscript.empty()) {
            piece.text += superscript(s.superscript);
            piece.form = Form::Power;
        }
        return piece;
    }

    std::string superscript(const std::string& text) const {
        // Primes sit on the line in both syntaxes: u⃗′, u'.
        if (text.find_first_not_of('\'') == std::string::npos) {
            std::string primes;
            for (std::size_t i = 0; i < text.size(); ++i) primes += m_tokens.unicode ? "\u2032" : "'";
            return primes;
        }
        if (m_tokens.unicode) {
            if (auto script = unicode_superscript(text)) return *script;
        }
        const bool simple = text.size() == 1 || (text.size() == 2 && text[0] == '-');
        return simple ? "^" + text : "^(" + text + ")";
    }

    Piece tuple(const ExprNode& node) {
        const bool square = node.bracket == Bracket::Square;
        return {std::string(square ? "[" : "(") + join(node.children, ", ") + (square ? "]" : ")")};
    }

    Piece matrix(const ExprNode& node) {
        if (node.rows <= 0 || node.columns <= 0 || node.children.size() != static_cast<std::size_t>(node.rows * node.columns)) {
            throw std::logic_error("expression tree: a matrix whose cells do not fill its rows");
        }
        const auto cell = [&](int r, int c) { return print(child(node, static_cast<std::size_t>(r * node.columns + c))).text; };
        std::string out;
        if (!node.bars) {
            out = "[";
            for (int r = 0; r < node.rows; ++r) {
                out += r > 0 ? ", [" : "[";
                for (int c = 0; c < node.columns; ++c) out += (c > 0 ? ", " : "") + cell(r, c);
                out += "]";
            }
            return {out + "]"};
        }
        // A determinant: cells separated by spaces, so compound cells get parentheses.
        out = "|";
        for (int r = 0; r < node.rows; ++r) {
            if (r > 0) out += "; ";
            for (int c = 0; c < node.columns; ++c) {
                const std::string text = cell(r, c);
                out += (c > 0 ? " " : "") + (text.find(' ') == std::string::npos ? text : in_parens(text));
            }
        }
        if (node.sign_row) {
            out += "; ";
            for (int c = 0; c < node.columns; ++c) out += (c > 0 ? " " : "") + (c % 2 == 0 ? std::string("+") : minus());
        }
        return {out + "|"};
    }

    Piece sum(const ExprNode& node) {
        Piece piece{"", Form::Sum};
        if (node.children.empty()) return {"0"};
        for (std::size_t i = 0; i < node.children.size(); ++i) {
            const Expr& term = child(node, i);
            if (i == 0) {
                const Piece first = print(term);
                piece.text = parenthesize(first, Place::FirstTerm, Printer::Linear);
                piece.negative = first.negative && first.form != Form::Relation;
                piece.starts_word = first.starts_word;
                continue;
            }
            if (auto magnitude = subtracted_magnitude(term)) {
                const Piece rest = print(*magnitude);
                piece.text += " " + minus() + " " + parenthesize(rest, Place::NegateOperand, Printer::Linear);
            } else {
                const Piece rest = print(term);
                piece.text += " + " + parenthesize(rest, Place::AddedTerm, Printer::Linear);
            }
        }
        return piece;
    }

    Piece negate(const ExprNode& node) {
        const Piece inner = print(child(node, 0));
        return {minus() + parenthesize(inner, Place::NegateOperand, Printer::Linear), Form::Negated, true};
    }

    // Whether two juxtaposed pieces would run together without a space.
    bool needs_space(const Piece& left, const Piece& right) const {
        if (left.text.empty() || right.text.empty()) return false;
        if (left.ends_word || right.starts_word) return true;
        const char l = left.text.back();
        const char r = right.text.front();
        if ((is_digit(l) || l == '.') && (is_digit(r) || r == '.')) return true;
        // ASCII subscripts and names run into a following letter: v_1 v_2, i j.
        return !m_tokens.unicode && is_alnum(l) && is_alnum(r) && !(is_digit(l) && is_letter(r) && left.form != Form::Power &&
                                                                     left.text.find('_') == std::string::npos);
    }

    Piece product(const ExprNode& node) {
        if (node.children.empty()) return {"1"};
        if (is_prose(node)) return prose(node);
        std::vector<Expr> factors = node.children;
        bool sign = false;
        if (auto magnitude = numerator_magnitude(child(node, 0))) {
            // −2k⃗, −(1/2)v̂: the sign of a leading number goes in front of the product.
            sign = true;
            factors[0] = *magnitude;
        }
        const bool implicit = node.product_style == ProductStyle::Implicit;
        std::string_view joiner = node.product_style == ProductStyle::Dot      ? m_tokens.dot
                                  : node.product_style == ProductStyle::Bullet ? m_tokens.bullet
                                                                               : m_tokens.cross;
        const Place place = implicit ? Place::ImplicitFactor : Place::ExplicitFactor;
        Piece out{"", implicit ? Form::Implicit : Form::Explicit};
        Piece previous;
        for (std::size_t i = 0; i < factors.size(); ++i) {
            if (!factors[i]) throw std::logic_error("expression tree: a product lacks a factor");
            Piece p = print(factors[i]);
            const bool first = i == 0;
            if (needs_parens(p, place, Printer::Linear, first, i + 1 == factors.size())) p = Piece{in_parens(p.text)};
            if (first) {
                out.starts_word = p.starts_word && !sign;
            } else if (implicit) {
                if (needs_space(previous, p)) out.text += " ";
            } else {
                out.text += joiner;
            }
            out.text += p.text;
            out.ends_word = p.ends_word;
            previous = std::move(p);
        }
        if (factors.size() == 1 && !sign) return previous;
        if (sign) {
            out.text = minus() + out.text;
            out.negative = true;
        }
        return out;
    }

    // Formulas and words: "N(q) = 3 and L(q) = √3". Nothing is parenthesized.
    Piece prose(const ExprNode& node) {
        Piece out{"", Form::Relation};
        Piece previous;
        for (std::size_t i = 0; i < node.children.size(); ++i) {
            Piece p = print(child(node, i));
            if (i > 0 && (previous.form == Form::Word || p.form == Form::Word || needs_space(previous, p))) out.text += " ";
            out.text += p.text;
            previous = std::move(p);
        }
        return out;
    }

    Piece fraction(const ExprNode& node) {
        Expr top = child(node, 0);
        bool sign = false;
        if (auto magnitude = numerator_magnitude(top)) {
            sign = true;
            top = *magnitude;
        }
        const Piece above = print(top);
        const Piece below = print(child(node, 1));
        const bool parens_above = needs_parens(above, Place::Numerator, Printer::Linear);
        Piece out;
        out.text = (sign ? minus() : "") + (parens_above ? in_parens(above.text) : above.text) + "/" +
                   parenthesize(below, Place::Denominator, Printer::Linear);
        out.form = Form::Slash;
        out.negative = sign;
        out.starts_word = !sign && above.starts_word && !parens_above;
        return out;
    }

    Piece root(const ExprNode& node) {
        const Piece inner = print(child(node, 0));
        if (!m_tokens.unicode) return {std::string(m_tokens.root) + "(" + inner.text + ")", Form::Atom, false, true};
        return {std::string(m_tokens.root) + parenthesize(inner, Place::Radicand, Printer::Linear), Form::Root};
    }

    Piece power(const ExprNode& node) {
        const Piece base = print(child(node, 0));
        const bool parens = needs_parens(base, Place::PowerBase, Printer::Linear);
        Piece out;
        out.text = parens ? in_parens(base.text) : base.text;
        out.starts_word = base.starts_word && !parens;
        const Expr& exponent = child(node, 1);
        if (auto k = integer_exponent(exponent)) {
            out.text += superscript(std::to_string(*k));
        } else {
            out.text += "^(" + print(exponent).text + ")";
        }
        out.form = Form::Power;
        return out;
    }

    Piece apply(const ExprNode& node) {
        const std::string argument = print(child(node, 0)).text;
        std::string_view name;
        switch (node.function) {
        case Function::Cos: name = "cos"; break;
        case Function::Sin: name = "sin"; break;
        case Function::Acos: name = m_tokens.acos; break;
        case Function::N: name = "N"; break;
        case Function::L: name = "L"; break;
        case Function::Skew: name = "Skew"; break;
        case Function::Exp: return {"e^(" + argument + ")", Form::Power};
        }
        const bool word = name.size() > 1;
        return {std::string(name) + "(" + argument + ")", Form::Atom, false, word};
    }

    Piece degrees(const ExprNode& node) {
        ++m_degrees_depth;
        const Piece inner = print(child(node, 0));
        --m_degrees_depth;
        const bool parens = needs_parens(inner, Place::DegreesValue, Printer::Linear);
        Piece out;
        out.text = (parens ? in_parens(inner.text) : inner.text) + std::string(m_tokens.degree);
        out.negative = inner.negative && !parens;
        out.form = m_tokens.unicode ? Form::Atom : Form::Coefficient;
        return out;
    }

    Piece chain(const ExprNode& node) {
        if (node.relations.size() + 1 != node.children.size()) throw std::logic_error("expression tree: a chain's relations do not fit");
        std::string out;
        for (std::size_t i = 0; i < node.children.size(); ++i) {
            if (i > 0) out += relation(node.relations[i - 1]);
            out += print(child(node, i)).text;
        }
        return {out, Form::Relation};
    }

    std::string_view relation(Relation r) const {
        switch (r) {
        case Relation::Equals: return m_tokens.equals;
        case Relation::Approx: return m_tokens.approx;
        case Relation::Implies: return m_tokens.implies;
        case Relation::Arrow: return m_tokens.arrow;
        }
        return m_tokens.equals;
    }

    const LinearTokens& m_tokens;
    const PrintOptions& m_options;
    int m_degrees_depth = 0; // > 0 while printing inside a Degrees node
};

} // namespace

const LinearTokens& unicode_tokens() { return unicode_table; }
const LinearTokens& ascii_tokens() { return ascii_table; }

std::optional<std::string> unicode_superscript(std::string_view text) { return map_script(text, superscripts); }
std::optional<std::string> unicode_subscript(std::string_view text) { return map_script(text, subscripts); }

std::string print_linear(const Expr& e, const LinearTokens& tokens, const PrintOptions& options) {
    return LinearPrinter(tokens, options).print(e).text;
}

} // namespace qtutor::detail
