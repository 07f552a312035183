#include "qtutor/core/input/input_lexer.hpp"

#include <array>
#include <cstdio>
#include <string>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/base/utf8.hpp"

namespace qtutor {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_ascii_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

struct Spelling {
    std::string_view text;
    TokenKind kind;
};

// Non-ASCII symbols, as UTF-8.
constexpr std::array<Spelling, 9> unicode_symbols{{
    {"\u2212", TokenKind::Minus},
    {"\u221A", TokenKind::Root},
    {"\u03C0", TokenKind::Pi},
    {"\u00B0", TokenKind::Degree},
    {"\u00B7", TokenKind::Times},
    {"\u22C5", TokenKind::Times},
    {"\u00D7", TokenKind::Times},
    {"\u00F7", TokenKind::Divide},
    {"\u27E8", TokenKind::LeftAngle},
}};
constexpr std::string_view right_angle_bracket = "\u27E9";

// No-break, thin and narrow no-break spaces, which copying from documents brings in.
constexpr std::array<std::string_view, 3> unicode_spaces{{"\u00A0", "\u2009", "\u202F"}};

// LaTeX commands that are just another spelling of a symbol.
constexpr std::array<Spelling, 9> latex_symbols{{
    {"sqrt", TokenKind::Root},
    {"pi", TokenKind::Pi},
    {"cdot", TokenKind::Times},
    {"times", TokenKind::Times},
    {"div", TokenKind::Divide},
    {"circ", TokenKind::Degree},
    {"degree", TokenKind::Degree},
    {"langle", TokenKind::LeftAngle},
    {"rangle", TokenKind::RightAngle},
}};

// LaTeX commands the parser reads itself (fractions, unit vectors, matrix environments, functions).
constexpr std::array<std::string_view, 14> latex_commands{{"frac", "dfrac", "tfrac", "vec", "mathbf", "begin", "end", "cos",
                                                            "sin", "tan", "arccos", "arcsin", "arctan", "exp"}};

class Lexer {
public:
    explicit Lexer(std::string_view text) : m_text(text) {}

    std::vector<Token> run() {
        while (m_pos < m_text.size()) {
            if (skip_space()) continue;
            const char c = m_text[m_pos];
            if (is_digit(c) || (c == '.' && m_pos + 1 < m_text.size() && is_digit(m_text[m_pos + 1]))) {
                number();
            } else if (is_letter(c)) {
                word();
            } else if (c == '\\') {
                command();
            } else if (c == '^') {
                degree_superscript();
            } else if (!ascii_symbol(c) && !unicode_symbol()) {
                unexpected_character();
            }
        }
        m_tokens.push_back({TokenKind::End, m_text.size(), m_text.size(), {}});
        return std::move(m_tokens);
    }

private:
    [[noreturn]] void fail(const std::string& message, std::size_t position) const {
        throw InputError(message, std::string(m_text), position);
    }

    bool starts_with(std::size_t at, std::string_view s) const { return m_text.substr(at).starts_with(s); }

    void push(TokenKind kind, std::size_t begin, std::size_t end) {
        m_tokens.push_back({kind, begin, end, m_text.substr(begin, end - begin)});
        m_pos = end;
    }

    bool skip_space() {
        if (is_ascii_space(m_text[m_pos])) {
            ++m_pos;
            return true;
        }
        for (const auto space : unicode_spaces) {
            if (starts_with(m_pos, space)) {
                m_pos += space.size();
                return true;
            }
        }
        return false;
    }

    void skip_spaces() {
        while (m_pos < m_text.size() && skip_space()) {
        }
    }

    void number() {
        const std::size_t begin = m_pos;
        std::size_t end = m_pos;
        while (end < m_text.size() && is_digit(m_text[end])) ++end;
        if (end + 1 < m_text.size() && m_text[end] == '.' && is_digit(m_text[end + 1])) {
            ++end;
            while (end < m_text.size() && is_digit(m_text[end])) ++end;
        }
        push(TokenKind::Number, begin, end);
    }

    void word() {
        std::size_t end = m_pos;
        while (end < m_text.size() && is_letter(m_text[end])) ++end;
        push(TokenKind::Word, m_pos, end);
    }

    void command() {
        const std::size_t begin = m_pos;
        std::size_t end = m_pos + 1;
        while (end < m_text.size() && is_letter(m_text[end])) ++end;
        const std::string_view name = m_text.substr(begin + 1, end - begin - 1);
        if (name.empty()) {
            // \, \; \: \! and "\ " are LaTeX spacing.
            if (end < m_text.size() && std::string_view(",;:! ").find(m_text[end]) != std::string_view::npos) {
                m_pos = end + 1;
                return;
            }
            if (end < m_text.size() && m_text[end] == '\\') {
                push(TokenKind::RowBreak, begin, end + 1);
                return;
            }
            unexpected_character();
        }
        if (name == "left" || name == "right") {
            m_pos = end; // sizing only: the bracket that follows is read as usual
            return;
        }
        for (const auto& s : latex_symbols) {
            if (s.text == name) {
                push(s.kind, begin, end);
                return;
            }
        }
        for (const auto known : latex_commands) {
            if (known == name) {
                m_tokens.push_back({TokenKind::Command, begin, end, name});
                m_pos = end;
                return;
            }
        }
        fail("unknown LaTeX command '\\" + std::string(name) + "'", begin);
    }

    // ^\circ and ^{\circ} are LaTeX's degree sign; any other ^ is a power (Power).
    void degree_superscript() {
        const std::size_t begin = m_pos;
        ++m_pos;
        skip_spaces();
        const bool braced = starts_with(m_pos, "{");
        if (braced) {
            ++m_pos;
            skip_spaces();
        }
        if (starts_with(m_pos, "\\circ") && !(m_pos + 5 < m_text.size() && is_letter(m_text[m_pos + 5]))) {
            m_pos += 5;
            skip_spaces();
            if (!braced) {
                push(TokenKind::Degree, begin, m_pos);
                return;
            }
            if (starts_with(m_pos, "}")) {
                push(TokenKind::Degree, begin, m_pos + 1);
                return;
            }
        }
        push(TokenKind::Power, begin, begin + 1);
    }

    bool ascii_symbol(char c) {
        TokenKind kind;
        switch (c) {
        case '+': kind = TokenKind::Plus; break;
        case '-': kind = TokenKind::Minus; break;
        case '*': kind = TokenKind::Times; break;
        case '/': kind = TokenKind::Divide; break;
        case '(': kind = TokenKind::LeftParen; break;
        case ')': kind = TokenKind::RightParen; break;
        case '[': kind = TokenKind::LeftBracket; break;
        case ']': kind = TokenKind::RightBracket; break;
        case '{': kind = TokenKind::LeftBrace; break;
        case '}': kind = TokenKind::RightBrace; break;
        case '<': kind = TokenKind::LeftAngle; break;
        case '>': kind = TokenKind::RightAngle; break;
        case ',': kind = TokenKind::Comma; break;
        case ';': kind = TokenKind::Semicolon; break;
        case '&': kind = TokenKind::Ampersand; break;
        default: return false;
        }
        push(kind, m_pos, m_pos + 1);
        return true;
    }

    bool unicode_symbol() {
        for (const auto& s : unicode_symbols) {
            if (starts_with(m_pos, s.text)) {
                push(s.kind, m_pos, m_pos + s.text.size());
                return true;
            }
        }
        if (starts_with(m_pos, right_angle_bracket)) {
            push(TokenKind::RightAngle, m_pos, m_pos + right_angle_bracket.size());
            return true;
        }
        return false;
    }

    [[noreturn]] void unexpected_character() const {
        const Utf8Char c = decode_utf8(m_text, m_pos);
        if (!c.valid) {
            std::array<char, 8> hex{};
            std::snprintf(hex.data(), hex.size(), "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(m_text[m_pos])));
            fail("unexpected byte " + std::string(hex.data()) + " (not UTF-8 text)", m_pos);
        }
        fail("unexpected character '" + std::string(m_text.substr(m_pos, c.size)) + "'", m_pos);
    }

    std::string_view m_text;
    std::size_t m_pos = 0;
    std::vector<Token> m_tokens;
};

} // namespace

std::vector<Token> tokenize(std::string_view text) { return Lexer(text).run(); }

bool has_decimal_literal(std::string_view text) {
    for (const Token& t : tokenize(text)) {
        if (t.kind == TokenKind::Number && t.text.find('.') != std::string_view::npos) return true;
    }
    return false;
}

} // namespace qtutor
