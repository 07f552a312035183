#include "qtutor/render/print/expr_printer.hpp"

#include <algorithm>
#include <cstddef>
#include <memory>
#include <stdexcept>

#include "qtutor/core/base/utf8.hpp"
#include "qtutor/render/print/latex_printer.hpp"
#include "qtutor/render/print/linear_printer.hpp"
#include "qtutor/render/print/print_support.hpp"

namespace qtutor {

namespace {

// Placeholders that stand for matrices in a one-line print: "\x01<index>\x02".
constexpr char placeholder_open = '\x01';
constexpr char placeholder_close = '\x02';

// The tree with every outermost matrix swapped for a placeholder symbol, which
// prints as an atom just like the matrix does, so the line around it keeps its
// parentheses and spacing.
Expr without_matrices(const Expr& e, std::vector<Expr>& matrices) {
    if (!e) return e;
    if (e->kind == ExprKind::Matrix) {
        matrices.push_back(e);
        return ex::sym(placeholder_open + std::to_string(matrices.size() - 1) + placeholder_close);
    }
    if (e->children.empty()) return e;
    ExprNode copy = e.node();
    for (auto& c : copy.children) c = without_matrices(c, matrices);
    return Expr(std::make_shared<const ExprNode>(std::move(copy)));
}

// Lines of equal display width with a row that lines up with the text around it.
struct Block {
    std::vector<std::string> lines;
    std::size_t baseline = 0;
    std::size_t width = 0;
};

std::string pad_to(std::string text, std::size_t width) {
    const std::size_t w = display_width(text);
    if (w < width) text.append(width - w, ' ');
    return text;
}

Block matrix_block(const ExprNode& node, const detail::LinearTokens& tokens, const PrintOptions& options) {
    std::vector<std::vector<std::string>> cells;
    for (int r = 0; r < node.rows; ++r) {
        std::vector<std::string> row;
        for (int c = 0; c < node.columns; ++c) {
            row.push_back(detail::print_linear(detail::child(node, static_cast<std::size_t>(r * node.columns + c)), tokens, options));
        }
        cells.push_back(std::move(row));
    }
    if (node.sign_row) {
        std::vector<std::string> signs;
        for (int c = 0; c < node.columns; ++c) signs.push_back(c % 2 == 0 ? "+" : std::string(tokens.minus));
        cells.push_back(std::move(signs));
    }
    std::vector<std::size_t> widths(static_cast<std::size_t>(node.columns), 0);
    for (const auto& row : cells) {
        for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], display_width(row[c]));
    }
    Block block;
    const std::size_t rows = cells.size();
    block.baseline = (rows - 1) / 2;
    for (std::size_t r = 0; r < rows; ++r) {
        std::string line;
        for (std::size_t c = 0; c < cells[r].size(); ++c) {
            if (c > 0) line += "  ";
            line.append(widths[c] - display_width(cells[r][c]), ' '); // right-aligned numbers
            line += cells[r][c];
        }
        std::string left = "|";
        std::string right = "|";
        if (!node.bars) {
            const bool one = rows == 1;
            const bool top = r == 0;
            const bool bottom = r + 1 == rows;
            if (!tokens.unicode || one) {
                left = "[";
                right = "]";
            } else {
                left = top ? "\u23A1" : bottom ? "\u23A3" : "\u23A2";
                right = top ? "\u23A4" : bottom ? "\u23A6" : "\u23A5";
            }
        } else if (tokens.unicode) {
            left = right = "\u2502";
        }
        block.lines.push_back(left + line + right);
    }
    block.width = display_width(block.lines.front());
    return block;
}

// Appends b to the right of a, their baselines on one row.
void append(Block& a, const Block& b) {
    const std::size_t above = std::max(a.baseline, b.baseline);
    const std::size_t below = std::max(a.lines.size() - a.baseline, b.lines.size() - b.baseline);
    std::vector<std::string> lines(above + below);
    for (std::size_t r = 0; r < lines.size(); ++r) {
        const std::ptrdiff_t ra = static_cast<std::ptrdiff_t>(r) - static_cast<std::ptrdiff_t>(above - a.baseline);
        const std::ptrdiff_t rb = static_cast<std::ptrdiff_t>(r) - static_cast<std::ptrdiff_t>(above - b.baseline);
        const bool in_a = ra >= 0 && ra < static_cast<std::ptrdiff_t>(a.lines.size());
        const bool in_b = rb >= 0 && rb < static_cast<std::ptrdiff_t>(b.lines.size());
        lines[r] = pad_to(in_a ? a.lines[static_cast<std::size_t>(ra)] : "", a.width) +
                   (in_b ? b.lines[static_cast<std::size_t>(rb)] : std::string(b.width, ' '));
    }
    a.lines = std::move(lines);
    a.baseline = above;
    a.width += b.width;
}

Block text_block(const std::string& text) { return Block{{text}, 0, display_width(text)}; }

} // namespace

std::string print(const Expr& e, Syntax syntax, const PrintOptions& options) {
    if (!e) return {};
    switch (syntax) {
    case Syntax::Unicode: return detail::print_linear(e, detail::unicode_tokens(), options);
    case Syntax::Ascii: return detail::print_linear(e, detail::ascii_tokens(), options);
    case Syntax::Latex: return detail::print_latex(e, options);
    }
    return {};
}

std::vector<std::string> print_block(const Expr& e, Syntax syntax, const PrintOptions& options) {
    if (!e) return {};
    if (syntax == Syntax::Latex) return {print(e, syntax, options)};
    const auto& tokens = syntax == Syntax::Unicode ? detail::unicode_tokens() : detail::ascii_tokens();
    std::vector<Expr> matrices;
    const std::string line = detail::print_linear(without_matrices(e, matrices), tokens, options);
    if (matrices.empty()) return {line};

    Block out = text_block("");
    std::size_t i = 0;
    while (i < line.size()) {
        const std::size_t open = line.find(placeholder_open, i);
        if (open == std::string::npos) {
            append(out, text_block(line.substr(i)));
            break;
        }
        const std::size_t close = line.find(placeholder_close, open);
        if (close == std::string::npos) throw std::logic_error("print_block: a broken matrix placeholder");
        if (open > i) append(out, text_block(line.substr(i, open - i)));
        const std::size_t index = std::stoul(line.substr(open + 1, close - open - 1));
        append(out, matrix_block(matrices.at(index).node(), tokens, options));
        i = close + 1;
    }
    for (auto& l : out.lines) l.erase(l.find_last_not_of(' ') + 1);
    return out.lines;
}

std::string print_number(const Number& n, NumberForm form, Syntax syntax, const PrintOptions& options) {
    return print(ex::num(n, form), syntax, options);
}

} // namespace qtutor
