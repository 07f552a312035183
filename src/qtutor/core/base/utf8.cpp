#include "qtutor/core/base/utf8.hpp"

#include <locale>
#include <optional>
#include <stdexcept>

namespace qtutor {

namespace {

bool is_combining_mark(char32_t code) {
    return (code >= 0x0300 && code <= 0x036F) || (code >= 0x20D0 && code <= 0x20FF) || (code >= 0xFE20 && code <= 0xFE2F);
}

} // namespace

Utf8Char decode_utf8(std::string_view text, std::size_t at) {
    constexpr Utf8Char invalid{U'\uFFFD', 1, false};
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[at + k]); };
    const unsigned char lead = byte(0);
    if (lead < 0x80) return {lead, 1, true};
    // The lead byte gives the length; the range of the second byte excludes overlong
    // forms (E0, F0), surrogates (ED) and code points past U+10FFFF (F4) (Unicode, table 3-7).
    std::size_t size = 0;
    char32_t code = 0;
    unsigned char low = 0x80;
    unsigned char high = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) {
        size = 2;
        code = lead & 0x1Fu;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        size = 3;
        code = lead & 0x0Fu;
        if (lead == 0xE0) low = 0xA0;
        if (lead == 0xED) high = 0x9F;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        size = 4;
        code = lead & 0x07u;
        if (lead == 0xF0) low = 0x90;
        if (lead == 0xF4) high = 0x8F;
    } else {
        return invalid;
    }
    if (text.size() - at < size) return invalid;
    for (std::size_t k = 1; k < size; ++k) {
        const unsigned char b = byte(k);
        if (b < (k == 1 ? low : 0x80) || b > (k == 1 ? high : 0xBF)) return invalid;
        code = (code << 6) | (b & 0x3Fu);
    }
    return {code, size, true};
}

bool is_valid_utf8(std::string_view text) {
    for (std::size_t at = 0; at < text.size();) {
        const Utf8Char c = decode_utf8(text, at);
        if (!c.valid) return false;
        at += c.size;
    }
    return true;
}

std::size_t display_width(std::string_view text) {
    std::size_t width = 0;
    for_each_codepoint(text, [&](const Utf8Char& c, std::size_t) {
        if (!is_combining_mark(c.code)) ++width;
    });
    return width;
}

namespace {

// The C library's Unicode case tables (glibc's C.UTF-8), or nothing.
const std::ctype<wchar_t>* unicode_ctype() {
    static const std::optional<std::locale> locale = []() -> std::optional<std::locale> {
        try {
            return std::locale("C.UTF-8");
        } catch (const std::runtime_error&) {
            return std::nullopt;
        }
    }();
    return locale ? &std::use_facet<std::ctype<wchar_t>>(*locale) : nullptr;
}

} // namespace

std::u32string case_folded(std::string_view text) {
    // A wchar_t of 2 bytes (Windows) cannot hold every code point: ASCII only there.
    const std::ctype<wchar_t>* ctype = sizeof(wchar_t) == 4 ? unicode_ctype() : nullptr;
    std::u32string folded;
    for_each_codepoint(text, [&](const Utf8Char& c, std::size_t) {
        char32_t code = c.code;
        if (code < 0x80) {
            if (code >= 'A' && code <= 'Z') code += 'a' - 'A';
        } else if (ctype != nullptr) {
            code = static_cast<char32_t>(ctype->tolower(static_cast<wchar_t>(code)));
        }
        folded += code;
    });
    return folded;
}

} // namespace qtutor
