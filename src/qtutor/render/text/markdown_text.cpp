#include "qtutor/render/text/markdown_text.hpp"

#include <vector>

#include "qtutor/render/text/latex_text.hpp"

namespace qtutor {

namespace {

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alnum(char c) { return is_letter(c) || is_digit(c); }
bool is_space(char c) { return c == ' ' || c == '\n' || c == '\t'; }

// The control word that replaces a control symbol CommonMark would read as an
// escaped punctuation character; empty where there is none to replace.
std::string_view control_word_for(char symbol) {
    switch (symbol) {
    case '|': return "\\Vert";
    case '{': return "\\lbrace";
    case '}': return "\\rbrace";
    case ',': return "\\thinspace";
    case ':': return "\\medspace";
    case ';': return "\\thickspace";
    case '!': return "\\negthinspace";
    default: return {};
    }
}

// a + b, with a space where a ends in a control word and b starts with a letter.
void append_math(std::string& a, std::string_view b) {
    std::size_t i = a.size();
    while (i > 0 && is_letter(a[i - 1])) --i;
    const bool control_word = i < a.size() && i > 0 && a[i - 1] == '\\';
    if (control_word && !b.empty() && is_letter(b.front())) a += ' ';
    a += b;
}

} // namespace

std::string markdown_inline_text(std::string_view text) {
    std::string out;
    for (char c : text) {
        switch (c) {
        case '\\':
        case '`':
        case '*':
        case '_':
        case '[':
        case ']':
        case '<':
        case '>':
        case '$':
        case '|':
        case '&':
        case '^':
        case '~': out += '\\'; break;
        default: break;
        }
        out += c == '\n' ? ' ' : c;
    }
    return out;
}

std::string markdown_math(std::string_view latex) {
    std::string out;
    bool spaced_rows = false;
    std::size_t i = 0;
    while (i < latex.size()) {
        const char c = latex[i];
        const char next = i + 1 < latex.size() ? latex[i + 1] : '\0';
        if (c == '\\' && is_letter(next)) {
            std::size_t end = i + 1;
            while (end < latex.size() && is_letter(latex[end])) ++end;
            const std::string_view word = latex.substr(i, end - i);
            if (word == "\\allowbreak") {
                while (end < latex.size() && is_space(latex[end])) ++end; // MathJax 3 does not know it
            } else {
                out.append(word);
            }
            i = end;
        } else if (c == '\\' && next == '\\') {
            // A row break; \\[1ex] spaces the rows, which \cr cannot: the whole
            // formula gets \arraystretch instead.
            i += 2;
            if (i < latex.size() && latex[i] == '[') {
                const std::size_t close = latex.find(']', i);
                i = close == std::string_view::npos ? latex.size() : close + 1;
                spaced_rows = true;
            }
            append_math(out, "\\cr");
        } else if (c == '\\' && !control_word_for(next).empty()) {
            append_math(out, control_word_for(next));
            i += 2;
        } else if (c == '\\') {
            out += c;
            if (next != '\0') out += next;
            i += 2;
        } else if (c == '|') {
            append_math(out, "\\vert");
            ++i;
        } else {
            if (is_letter(c)) {
                append_math(out, latex.substr(i, 1)); // after a control word put in above
            } else {
                out += is_space(c) ? ' ' : c;
            }
            ++i;
            // _ after a letter or digit cannot open emphasis; elsewhere a space after
            // it (or after * or ~) keeps it from opening; a space after < or & keeps
            // them from starting a tag or an entity, and one after ] a link.
            const bool opener = (c == '_' && (out.size() < 2 || !is_alnum(out[out.size() - 2]))) || c == '*' ||
                                c == '~' || c == '<' || c == '&';
            const bool link = c == ']' && next == '(';
            if ((opener || link) && next != '\0' && !is_space(next)) out += ' ';
        }
    }
    const std::size_t first = out.find_first_not_of(' ');
    if (first == std::string::npos) return {};
    out = out.substr(first, out.find_last_not_of(' ') - first + 1);
    if (spaced_rows) out.insert(0, "\\def\\arraystretch{1.5}");
    return "$" + out + "$";
}

std::string markdown_text(std::string_view text) {
    std::vector<TextRun> runs = text_and_math(text);
    for (std::size_t k = 1; k < runs.size(); ++k) {
        TextRun& before = runs[k - 1];
        TextRun& run = runs[k];
        // The letter a sub- or superscript belongs to goes with it: q₁ is $q_{1}$, not q$_{1}$.
        if (run.math && !before.math && (run.text.front() == '_' || run.text.front() == '^')) {
            const std::string& w = before.text;
            if (!w.empty() && is_letter(w.back()) && (w.size() == 1 || !is_alnum(w[w.size() - 2]))) {
                run.text.insert(0, 1, w.back());
                before.text.pop_back();
            }
        }
        // Digits right after math go into it: pandoc ends no $…$ before a digit.
        if (!run.math && before.math) {
            std::size_t digits = 0;
            while (digits < run.text.size() && is_digit(run.text[digits])) ++digits;
            before.text += run.text.substr(0, digits);
            run.text.erase(0, digits);
        }
    }
    std::string out;
    std::string math;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const TextRun& run = runs[k];
        // Math, spaces, math is one formula: q₁ • q₂ is $q_{1} \bullet q_{2}$.
        const bool between = !math.empty() && k + 1 < runs.size() && runs[k + 1].math &&
                             run.text.find_first_not_of(' ') == std::string::npos;
        if (run.math) {
            append_math(math, run.text);
        } else if (between) {
            if (!run.text.empty()) math += ' ';
        } else if (!run.text.empty()) {
            if (!math.empty()) out += markdown_math(math);
            math.clear();
            out += markdown_inline_text(run.text);
        }
    }
    if (!math.empty()) out += markdown_math(math);
    return out;
}

} // namespace qtutor
