#include "qtutor/render/text/file_name.hpp"

#include <cctype>

namespace qtutor {

std::string safe_file_name(std::string_view text) {
    constexpr std::size_t max_bytes = 63; // one left for the '_' that may be put in front
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
        const auto lead = static_cast<unsigned char>(text[i]);
        // Whole UTF-8 sequences are kept (names in any script); a broken one becomes '_'.
        std::size_t length = lead < 0x80 ? 1 : lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 0;
        bool valid = length > 0 && i + length <= text.size();
        for (std::size_t k = 1; valid && k < length; ++k) {
            valid = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
        }
        std::string_view piece = "_";
        if (valid && length > 1) {
            piece = text.substr(i, length);
        } else if (valid && (std::isalnum(lead) || lead == '-' || lead == '_' || lead == '.')) {
            piece = text.substr(i, 1);
        }
        if (out.size() + piece.size() > max_bytes) break;
        out += piece;
        i += valid ? length : 1;
    }
    // No hidden files, no names that read as options, never empty.
    if (out.empty() || out.front() == '.' || out.front() == '-') out.insert(out.begin(), '_');
    return out;
}

} // namespace qtutor
