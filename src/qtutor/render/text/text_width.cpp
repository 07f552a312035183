#include "qtutor/render/text/text_width.hpp"

#include <algorithm>
#include <vector>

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

std::string text_with_caret(std::string_view text, std::size_t position) {
    const std::size_t column = display_width(text.substr(0, std::min(position, text.size())));
    return "  " + std::string(text) + "\n  " + std::string(column, ' ') + "^\n";
}

} // namespace qtutor
