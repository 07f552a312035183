#include "qtutor/render/print/latex_printer.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "qtutor/render/text/latex_text.hpp"
#include "qtutor/render/print/number_layout.hpp"
#include "qtutor/render/print/print_support.hpp"

namespace qtutor::detail {

namespace {

// "…\pi" ends with a control word, which would swallow a following letter.
bool ends_with_control_word(const std::string& text) {
    std::size_t i = text.size();
    while (i > 0 && is_letter(text[i - 1])) --i;
    return i < text.size() && i > 0 && text[i - 1] == '\\';
}

class LatexPrinter {
public:
    explicit LatexPrinter(const PrintOptions& options) : m_options(options) {}

    // top: reached from the root through chains, lists and sentences only.
    Piece print(const Expr& e, bool top) {
        if (!e) throw std::logic_error("expression tree: empty node");
        const ExprNode& node = e.node();
        switch (node.kind) {
        case ExprKind::Number: return number(node.number, node.form);
        case ExprKind::Symbol: return symbol(node.symbol);
        case ExprKind::Text: return {"\\text{ " + latex_text(node.text) + " }", Form::Word, false, true, true};
        case ExprKind::Tuple: return tuple(node);
        case ExprKind::Matrix: return matrix(node);
        case ExprKind::Sum: return sum(node);
        case ExprKind::Negate: return negate(node);
        case ExprKind::Product: return product(node, top);
        case ExprKind::Fraction: return fraction(node);
        case ExprKind::Sqrt: return sqrt(node);
        case ExprKind::Power: return power(node);
        case ExprKind::Apply: return apply(node);
        case ExprKind::Paren: return {in_parens(inner(node))};
        case ExprKind::Degrees: return degrees(node);
        case ExprKind::Norm: return {"\\|" + inner(node) + "\\|"};
        case ExprKind::Abs: return {"|" + inner(node) + "|"};
        case ExprKind::Chain: return chain(node, top);
        case ExprKind::List: return list(node, top);
        }
        throw std::logic_error("expression tree: unknown node kind");
    }

private:
    std::string inner(const ExprNode& node) { return print(child(node, 0), false).text; }

    std::string breaking(bool top) const { return top && m_options.latex_breaks ? " \\allowbreak " : " "; }

    static std::string surd(const Integer& coefficient, const Integer& radicand) {
        if (radicand == 1) return coefficient.to_string();
        if (coefficient == 1) return "\\sqrt{" + radicand.to_string() + "}";
        return coefficient.to_string() + "\\sqrt{" + radicand.to_string() + "}";
    }

    Piece number(const Number& n, NumberForm form) const {
        if (const auto integer = exact_integer(n)) {
            Piece piece;
            piece.negative = *integer < 0;
            piece.text = piece.negative ? "-" + std::to_string(-*integer) : std::to_string(*integer);
            return piece;
        }
        const NumberLayout layout = layout_number(n, form, m_options, m_degrees_depth > 0);
        Piece piece;
        piece.negative = layout.negative;
        const std::string sign = layout.negative ? "-" : "";
        if (!layout.decimal.empty()) {
            piece.text = sign + layout.decimal;
            return piece;
        }
        if (layout.denominator_radicand > 1) {
            piece.text = sign + "\\frac{" + layout.numerator[0].coefficient.to_string() + "}{" +
                         surd(layout.denominator, layout.denominator_radicand) + "}";
            piece.form = Form::Slash;
            return piece;
        }
        std::string top;
        for (std::size_t i = 0; i < layout.numerator.size(); ++i) {
            const auto& term = layout.numerator[i];
            if (i > 0) top += term.minus ? " - " : " + ";
            top += surd(term.coefficient, term.radicand);
        }
        if (layout.denominator > 1) {
            piece.text = sign + "\\frac{" + top + "}{" + layout.denominator.to_string() + "}";
            piece.form = Form::Slash;
        } else {
            piece.text = sign + top;
            if (layout.numerator.size() > 1) {
                piece.form = Form::Sum;
            } else if (layout.numerator[0].radicand > 1) {
                piece.form = layout.numerator[0].coefficient == 1 ? Form::Root : Form::Coefficient;
            }
        }
        return piece;
    }

    static Piece symbol(const Symbol& s) {
        const GreekLetter* letter = greek_letter(s.base);
        std::string base = letter == nullptr ? s.base : std::string(letter->latex);
        switch (s.decoration) {
        case Decoration::None: break;
        case Decoration::Tilde: base = "\\tilde{" + base + "}"; break;
        case Decoration::Hat: base = "\\hat{" + base + "}"; break;
        case Decoration::Vec: base = "\\vec{" + base + "}"; break;
        }
        Piece piece{base};
        if (!s.subscript.empty()) piece.text += "_{" + s.subscript + "}";
        if (!s.superscript.empty()) {
            // Primes need no braces: \vec{u}'.
            const bool primes = s.superscript.find_first_not_of('\'') == std::string::npos;
            piece.text += primes ? s.superscript : "^{" + s.superscript + "}";
            piece.form = Form::Power;
        }
        return piece;
    }

    Piece tuple(const ExprNode& node) {
        const bool square = node.bracket == Bracket::Square;
        std::string out = square ? "[" : "(";
        for (std::size_t i = 0; i < node.children.size(); ++i) out += (i > 0 ? ", " : "") + print(child(node, i), false).text;
        return {out + (square ? "]" : ")")};
    }

    Piece matrix(const ExprNode& node) {
        if (node.rows <= 0 || node.columns <= 0 || node.children.size() != static_cast<std::size_t>(node.rows * node.columns)) {
            throw std::logic_error("expression tree: a matrix whose cells do not fill its rows");
        }
        const std::string environment = node.bars ? "vmatrix" : "bmatrix";
        std::vector<std::string> cells;
        for (std::size_t i = 0; i < node.children.size(); ++i) cells.push_back(print(child(node, i), false).text);
        // Rows of fractions get room between them: at the default spacing a row's
        // denominators touch the next row's numerators (in LaTeX and KaTeX alike).
        const bool tall = std::any_of(cells.begin(), cells.end(),
                                      [](const std::string& cell) { return cell.find("\\frac") != std::string::npos; });
        const char* row_break = tall ? " \\\\[1ex] " : " \\\\ ";
        std::string out = "\\begin{" + environment + "} ";
        for (int r = 0; r < node.rows; ++r) {
            if (r > 0) out += row_break;
            for (int c = 0; c < node.columns; ++c) {
                if (c > 0) out += " & ";
                out += cells[static_cast<std::size_t>(r * node.columns + c)];
            }
        }
        if (node.sign_row) {
            out += row_break;
            for (int c = 0; c < node.columns; ++c) out += std::string(c > 0 ? " & " : "") + (c % 2 == 0 ? "+" : "-");
        }
        return {out + " \\end{" + environment + "}"};
    }

    Piece sum(const ExprNode& node) {
        if (node.children.empty()) return {"0"};
        Piece piece{"", Form::Sum};
        for (std::size_t i = 0; i < node.children.size(); ++i) {
            const Expr& term = child(node, i);
            if (i == 0) {
                const Piece first = print(term, false);
                piece.text = parenthesize(first, Place::FirstTerm, Printer::Latex);
                piece.negative = first.negative && first.form != Form::Relation;
                continue;
            }
            if (auto magnitude = subtracted_magnitude(term)) {
                const Piece rest = print(*magnitude, false);
                piece.text += " - " + parenthesize(rest, Place::NegateOperand, Printer::Latex);
            } else {
                const Piece rest = print(term, false);
                piece.text += " + " + parenthesize(rest, Place::AddedTerm, Printer::Latex);
            }
        }
        return piece;
    }

    Piece negate(const ExprNode& node) {
        const Piece p = print(child(node, 0), false);
        return {"-" + parenthesize(p, Place::NegateOperand, Printer::Latex), Form::Negated, true};
    }

    // Juxtaposed pieces: 2\,3 between numbers, a space after a control word before a letter.
    static std::string separator(const Piece& left, const Piece& right) {
        if (left.text.empty() || right.text.empty()) return {};
        const char r = right.text.front();
        if ((is_digit(left.text.back()) || left.text.back() == '.') && (is_digit(r) || r == '.')) return "\\,";
        if (ends_with_control_word(left.text) && is_letter(r)) return " ";
        return {};
    }

    Piece product(const ExprNode& node, bool top) {
        if (node.children.empty()) return {"1"};
        if (is_prose(node)) {
            Piece out{"", Form::Relation};
            Piece previous;
            for (std::size_t i = 0; i < node.children.size(); ++i) {
                Piece p = print(child(node, i), top);
                if (i > 0) out.text += separator(previous, p);
                out.text += p.text;
                previous = std::move(p);
            }
            return out;
        }
        std::vector<Expr> factors = node.children;
        bool sign = false;
        if (auto magnitude = numerator_magnitude(child(node, 0))) {
            sign = true;
            factors[0] = *magnitude;
        }
        const bool implicit = node.product_style == ProductStyle::Implicit;
        const std::string_view joiner = node.product_style == ProductStyle::Dot      ? " \\cdot "
                                        : node.product_style == ProductStyle::Bullet ? " \\bullet "
                                                                                     : " \\times ";
        const Place place = implicit ? Place::ImplicitFactor : Place::ExplicitFactor;
        Piece out{"", implicit ? Form::Implicit : Form::Explicit};
        Piece previous;
        for (std::size_t i = 0; i < factors.size(); ++i) {
            if (!factors[i]) throw std::logic_error("expression tree: a product lacks a factor");
            Piece p = print(factors[i], false);
            if (needs_parens(p, place, Printer::Latex, i == 0, i + 1 == factors.size())) p = Piece{in_parens(p.text)};
            if (i > 0) out.text += implicit ? separator(previous, p) : std::string(joiner);
            out.text += p.text;
            previous = std::move(p);
        }
        if (factors.size() == 1 && !sign) return previous;
        if (sign) {
            out.text = "-" + out.text;
            out.negative = true;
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
        const std::string above = parenthesize(print(top, false), Place::Numerator, Printer::Latex);
        const std::string below = parenthesize(print(child(node, 1), false), Place::Denominator, Printer::Latex);
        return {(sign ? "-" : "") + ("\\frac{" + above + "}{" + below + "}"), Form::Slash, sign};
    }

    Piece sqrt(const ExprNode& node) {
        return {"\\sqrt{" + parenthesize(print(child(node, 0), false), Place::Radicand, Printer::Latex) + "}", Form::Root};
    }

    Piece power(const ExprNode& node) {
        const Piece base = print(child(node, 0), false);
        const std::string exponent = print(child(node, 1), false).text;
        return {parenthesize(base, Place::PowerBase, Printer::Latex) + "^{" + exponent + "}", Form::Power};
    }

    Piece apply(const ExprNode& node) {
        const std::string argument = inner(node);
        std::string_view name;
        switch (node.function) {
        case Function::Cos: name = "\\cos"; break;
        case Function::Sin: name = "\\sin"; break;
        case Function::Acos: name = "\\cos^{-1}"; break;
        case Function::N: name = "N"; break;
        case Function::L: name = "L"; break;
        case Function::Skew: name = "\\operatorname{Skew}"; break;
        case Function::Exp: return {"e^{" + argument + "}", Form::Power};
        }
        return {std::string(name) + "(" + argument + ")", Form::Atom, false, name.front() == '\\'};
    }

    Piece degrees(const ExprNode& node) {
        ++m_degrees_depth;
        const Piece p = print(child(node, 0), false);
        --m_degrees_depth;
        const bool parens = needs_parens(p, Place::DegreesValue, Printer::Latex);
        return {(parens ? in_parens(p.text) : p.text) + "^{\\circ}", Form::Atom, !parens && p.negative};
    }

    std::string_view relation(Relation r) const {
        switch (r) {
        case Relation::Equals: return " =";
        case Relation::Approx: return " \\approx";
        case Relation::Implies: return " \\Rightarrow";
        case Relation::Arrow: return " \\rightarrow";
        }
        return " =";
    }

    Piece chain(const ExprNode& node, bool top) {
        if (node.relations.size() + 1 != node.children.size()) throw std::logic_error("expression tree: a chain's relations do not fit");
        std::string out;
        for (std::size_t i = 0; i < node.children.size(); ++i) {
            if (i > 0) out += std::string(relation(node.relations[i - 1])) + breaking(top);
            out += print(child(node, i), top).text;
        }
        return {out, Form::Relation};
    }

    Piece list(const ExprNode& node, bool top) {
        std::string out;
        for (std::size_t i = 0; i < node.children.size(); ++i) {
            if (i > 0) out += "," + breaking(top);
            out += print(child(node, i), top).text;
        }
        return {out, Form::Relation};
    }

    const PrintOptions& m_options;
    int m_degrees_depth = 0; // > 0 while printing inside a Degrees node
};

} // namespace

std::string print_latex(const Expr& e, const PrintOptions& options) { return LatexPrinter(options).print(e, true).text; }

} // namespace qtutor::detail
