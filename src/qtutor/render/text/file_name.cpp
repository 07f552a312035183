#include "qtutor/render/text/file_name.hpp"

#include <cctype>

#include "qtutor/core/base/utf8.hpp"

namespace qtutor {

std::string safe_file_name(std::string_view text) {
    constexpr std::size_t max_bytes = 63; // one left for the '_' that may be put in front
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
        // Whole UTF-8 characters are kept (names in any script); a byte that is not UTF-8 becomes '_'.
        const Utf8Char c = decode_utf8(text, i);
        std::string_view piece = "_";
        if (c.valid && c.size > 1) {
            piece = text.substr(i, c.size);
        } else if (c.valid && (std::isalnum(static_cast<int>(c.code)) || c.code == '-' || c.code == '_' || c.code == '.')) {
            piece = text.substr(i, 1);
        }
        if (out.size() + piece.size() > max_bytes) break;
        out += piece;
        i += c.size;
    }
    // No hidden files, no names that read as options, never empty.
    if (out.empty() || out.front() == '.' || out.front() == '-') out.insert(out.begin(), '_');
    return out;
}

} // namespace qtutor
