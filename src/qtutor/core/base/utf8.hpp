#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace qtutor {

// One character of UTF-8 text, as decode_utf8 reads it.
struct Utf8Char {
    char32_t code = 0;    // the code point; U+FFFD for a byte that is not UTF-8
    std::size_t size = 1; // its bytes: 1 to 4, and 1 for a byte that is not UTF-8
    bool valid = true;
};

// The character that starts at byte `at` of text (at < text.size()). This is the
// one rule of what is UTF-8 for every reader and writer in qtutor: well-formed as
// Unicode defines it (no overlong forms, no surrogates, nothing past U+10FFFF, no
// sequence cut short). Anything else is one invalid byte; the next starts afresh.
Utf8Char decode_utf8(std::string_view text, std::size_t at);

// Calls visit(character, byte offset) for each character of text, in order.
template <typename Visit>
void for_each_codepoint(std::string_view text, Visit&& visit) {
    for (std::size_t at = 0; at < text.size();) {
        const Utf8Char c = decode_utf8(text, at);
        visit(c, at);
        at += c.size;
    }
}

// Whether all of text is well-formed UTF-8.
bool is_valid_utf8(std::string_view text);

// The terminal columns text takes: one per character (an invalid byte shows as
// one U+FFFD), none for combining marks (the accents of q̃, v̂, v⃗). A caret under
// byte n of a line stands display_width(first n bytes) columns in.
std::size_t display_width(std::string_view text);

// The code points of text, each in lower case by Unicode's simple case mapping
// (É and é, Ω and ω, Ж and ж), for telling which names a file system that ignores
// case (macOS, Windows) would take as one. Only ASCII where the C library has no
// C.UTF-8 locale.
std::u32string case_folded(std::string_view text);

} // namespace qtutor
