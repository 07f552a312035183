#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace qtutor {

// The pieces of typed input that input_parser reads. Several spellings map to
// one kind (− and - are Minus; √, sqrt and \sqrt are all read as a root), so
// the parser deals with meanings, not spellings.
enum class TokenKind {
    Number,       // 12, 0.25, .5 (digits with at most one decimal point)
    Word,         // a run of ASCII letters: sqrt, pi, i, deg, rad
    Command,      // a LaTeX command; text is its name without the backslash: frac, vec
    Plus,         // +
    Minus,        // - − (U+2212)
    Times,        // * · ⋅ × \cdot \times
    Divide,       // / ÷ \div
    Root,         // √ \sqrt
    Pi,           // π \pi
    Degree,       // ° ^\circ ^{\circ} \circ \degree
    LeftParen,    // (
    RightParen,   // )
    LeftBracket,  // [
    RightBracket, // ]
    LeftBrace,    // {
    RightBrace,   // }
    LeftAngle,    // < ⟨
    RightAngle,   // > ⟩
    Comma,        // ,
    Semicolon,    // ; (between components written with decimal commas, or between matrix rows)
    Power,        // ^ (not ^\circ, which is Degree)
    Ampersand,    // & (a column break in a LaTeX matrix)
    RowBreak,     // \\ (a row break in a LaTeX matrix)
    End,          // end of input; begin = end = the input's size
};

// One token: its kind, the bytes [begin, end) of the input it covers, and
// those bytes (for a Command, only the name after the backslash).
struct Token {
    TokenKind kind = TokenKind::End;
    std::size_t begin = 0;
    std::size_t end = 0;
    std::string_view text;
};

// Splits text into tokens, skipping white space (including no-break space and
// LaTeX spacing such as \, and \left / \right), and appends an End token.
// LaTeX commands read by the parser (\frac, \vec, \begin, ...) become Command tokens.
// Throws InputError at the first character that starts no token.
std::vector<Token> tokenize(std::string_view text);

// Whether text (already read without error) holds a number written with a
// decimal point, 0.25 or .5: the user works in decimals.
bool has_decimal_literal(std::string_view text);

} // namespace qtutor
