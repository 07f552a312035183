#include "qtutor/render/text/text_width.hpp"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "qtutor/core/base/utf8.hpp"

namespace qtutor {

std::string wrap_words(std::string_view text, std::string_view first_prefix, std::size_t indent, std::size_t width) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && text[i] == ' ') ++i;
        const std::size_t start = i;
        while (i < text.size() && text[i] != ' ') ++i;
        if (i > start) words.push_back(text.substr(start, i - start));
    }
    std::string out(first_prefix);
    std::size_t column = display_width(first_prefix);
    bool line_empty = true;
    for (const auto word : words) {
        const std::size_t w = display_width(word);
        if (!line_empty && column + 1 + w > width) {
            out += '\n';
            out.append(indent, ' ');
            column = indent;
            line_empty = true;
        }
        if (!line_empty) {
            out += ' ';
            ++column;
        }
        out += word;
        column += w;
        line_empty = false;
    }
    out += '\n';
    return out;
}

namespace {

bool is_control(char32_t c) { return c < 0x20 || (c >= 0x7F && c <= 0x9F); }

// One character as the terminal is shown it.
std::string shown(std::string_view text, const Utf8Char& c, std::size_t at) {
    if (!c.valid) return fmt::format("\\x{:02x}", static_cast<unsigned char>(text[at]));
    if (c.code == '\t' || c.code == '\n' || !is_control(c.code)) return std::string(text.substr(at, c.size));
    if (c.code < 0x80) return fmt::format("\\x{:02x}", static_cast<unsigned>(c.code));
    return fmt::format("\\u{:04x}", static_cast<unsigned>(c.code));
}

} // namespace

std::string terminal_text(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for_each_codepoint(text, [&](const Utf8Char& c, std::size_t at) { out += shown(text, c, at); });
    return out;
}

std::string text_with_caret(std::string_view text, std::size_t position) {
    // Each character as shown, with its columns; the caret goes under the one at `position`.
    struct Piece {
        std::string text;
        std::size_t width;
    };
    std::vector<Piece> pieces;
    std::size_t caret = 0; // the piece the caret is under
    std::size_t total = 0;
    for_each_codepoint(text, [&](const Utf8Char& c, std::size_t at) {
        std::string s = c.code == '\t' || c.code == '\n' ? std::string(" ") : shown(text, c, at);
        if (at < position) caret = pieces.size() + 1;
        const std::size_t w = display_width(s);
        total += w;
        pieces.push_back({std::move(s), w});
    });
    if (position >= text.size()) caret = pieces.size();
    // The window: all when it fits, else caret_window columns with the caret near the middle.
    std::size_t first = 0;
    std::size_t last = pieces.size();
    if (total > caret_window) {
        std::size_t width = 0;
        first = caret;
        while (first > 0 && width + pieces[first - 1].width <= caret_window / 2) width += pieces[--first].width;
        last = first;
        width = 0;
        while (last < pieces.size() && width + pieces[last].width <= caret_window) width += pieces[last++].width;
    }
    std::string line = first > 0 ? "…" : "";
    std::size_t column = first > 0 ? 1 : 0;
    for (std::size_t i = first; i < last; ++i) {
        if (i < caret) column += pieces[i].width;
        line += pieces[i].text;
    }
    if (last < pieces.size()) line += "…";
    return "  " + line + "\n  " + std::string(column, ' ') + "^\n";
}

} // namespace qtutor
