#include "qtutor/render/text/latex_text.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "qtutor/core/base/utf8.hpp"

namespace qtutor {

namespace {

// The code point at text[i]; advances i. A byte that is not UTF-8 is U+FFFD, copied as it is.
char32_t next_code_point(std::string_view text, std::size_t& i) {
    const Utf8Char c = decode_utf8(text, i);
    i += c.size;
    return c.code;
}

struct MathChar {
    char32_t code;
    std::string_view latex;
};

// Characters that only exist in math: written as math.
constexpr std::array<MathChar, 25> math_chars{{
    {U'\u2212', "-"},           {U'\u00D7', "\\times"},     {U'\u00B7', "\\cdot"},   {U'\u2022', "\\bullet"},
    {U'\u2248', "\\approx"},    {U'\u21D2', "\\Rightarrow"}, {U'\u2192', "\\rightarrow"}, {U'\u00B0', "^{\\circ}"},
    {U'\u2016', "\\|"},         {U'\u221A', "\\surd"},      {U'\u03B8', "\\theta"},  {U'\u03C6', "\\phi"},
    {U'\u03B1', "\\alpha"},     {U'\u03B2', "\\beta"},      {U'\u03C0', "\\pi"},     {U'\u2260', "\\neq"},
    {U'\u2264', "\\leq"},       {U'\u2265', "\\geq"},       {U'\u00B1', "\\pm"},     {U'\u221E', "\\infty"},
    {U'\u2208', "\\in"},        {U'\u27E8', "\\langle"}, {U'\u27E9', "\\rangle"},
    {U'\u2080', "_{0}"},        {U'\u2099', "_{n}"},
}};

// Superscript and subscript characters, collected into one ^{…} or _{…}.
char superscript_char(char32_t c) {
    switch (c) {
    case U'\u2070': return '0';
    case U'\u00B9': return '1';
    case U'\u00B2': return '2';
    case U'\u00B3': return '3';
    case U'\u207B': return '-';
    case U'\u207A': return '+';
    case U'\u207F': return 'n';
    default: return c >= U'\u2074' && c <= U'\u2079' ? static_cast<char>('4' + (c - U'\u2074')) : '\0';
    }
}

char subscript_char(char32_t c) {
    if (c >= U'\u2080' && c <= U'\u2089') return static_cast<char>('0' + (c - U'\u2080'));
    if (c == U'\u208B') return '-';
    if (c == U'\u208A') return '+';
    if (c == U'\u2099') return 'n';
    return '\0';
}

std::string_view accent(char32_t c) {
    switch (c) {
    case U'\u0303': return "\\tilde";
    case U'\u0302': return "\\hat";
    case U'\u20D7': return "\\vec";
    default: return {};
    }
}

std::string_view text_special(char c) {
    switch (c) {
    case '\\': return "\\textbackslash{}";
    case '{': return "\\{";
    case '}': return "\\}";
    case '$': return "\\$";
    case '&': return "\\&";
    case '#': return "\\#";
    case '^': return "\\textasciicircum{}";
    case '_': return "\\_";
    case '~': return "\\textasciitilde{}";
    case '%': return "\\%";
    case '<': return "\\textless{}";
    case '>': return "\\textgreater{}";
    case '|': return "\\textbar{}";
    default: return {};
    }
}

} // namespace

std::vector<TextRun> text_and_math(std::string_view text) {
    std::vector<TextRun> runs;
    std::string words;
    std::string math; // pending inline math, so that neighbours share one run
    const auto flush = [&] {
        while (!math.empty() && math.back() == ' ') math.pop_back();
        if (!math.empty()) runs.push_back({true, math});
        math.clear();
    };
    const auto flush_words = [&] {
        if (!words.empty()) runs.push_back({false, words});
        words.clear();
    };
    std::size_t i = 0;
    while (i < text.size()) {
        const std::size_t start = i;
        const char32_t cp = next_code_point(text, i);
        // A letter followed by a combining accent: q̃ → \tilde{q}.
        std::size_t after = i;
        if (after < text.size()) {
            std::size_t probe = after;
            const char32_t mark = next_code_point(text, probe);
            if (auto command = accent(mark); !command.empty()) {
                std::string base;
                if (cp < 0x80) {
                    base = std::string(1, static_cast<char>(cp));
                } else {
                    base = latex_text(text.substr(start, after - start));
                    if (base.size() > 2 && base.front() == '$' && base.back() == '$') base = base.substr(1, base.size() - 2);
                }
                flush_words();
                math += std::string(command) + "{" + base + "}";
                i = probe;
                continue;
            }
        }
        if (const char up = superscript_char(cp)) {
            std::string digits(1, up);
            while (i < text.size()) {
                std::size_t probe = i;
                const char more = superscript_char(next_code_point(text, probe));
                if (!more) break;
                digits += more;
                i = probe;
            }
            flush_words();
            math += "^{" + digits + "}";
            continue;
        }
        if (const char down = subscript_char(cp)) {
            std::string digits(1, down);
            while (i < text.size()) {
                std::size_t probe = i;
                const char more = subscript_char(next_code_point(text, probe));
                if (!more) break;
                digits += more;
                i = probe;
            }
            flush_words();
            math += "_{" + digits + "}";
            continue;
        }
        const auto* it = std::find_if(math_chars.begin(), math_chars.end(), [cp](const MathChar& m) { return m.code == cp; });
        if (it != math_chars.end()) {
            // A command followed by a letter needs a separating space inside math.
            flush_words();
            math += it->latex;
            if (it->latex.back() >= 'a' && it->latex.back() <= 'z' && it->latex.front() == '\\') math += ' ';
            continue;
        }
        flush();
        words.append(text.substr(start, i - start));
    }
    flush();
    flush_words();
    return runs;
}

std::string latex_text(std::string_view text) {
    std::string out;
    for (const TextRun& run : text_and_math(text)) {
        if (run.math) {
            out += "$" + run.text + "$";
            continue;
        }
        for (const char c : run.text) {
            const std::string_view special = text_special(c);
            if (!special.empty()) {
                out += special;
            } else {
                out += c;
            }
        }
    }
    return out;
}

} // namespace qtutor
