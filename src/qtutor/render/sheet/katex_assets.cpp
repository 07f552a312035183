#include "qtutor/render/sheet/katex_assets.hpp"

#include <algorithm>
#include <stdexcept>

#include "qtutor/katex/katex.hpp"

namespace qtutor {

namespace {

// One entry of a @font-face src list, `url(fonts/X.woff2) format('woff2')`, as
// an inline data: URI, or "" for a format other than WOFF2.
std::string inline_source(std::string_view entry) {
    const std::size_t open = entry.find("url(");
    const std::size_t close = entry.find(')', open);
    if (open == std::string_view::npos || close == std::string_view::npos) {
        throw std::logic_error("katex.min.css: a font source without url(…): " + std::string(entry));
    }
    std::string_view name = entry.substr(open + 4, close - open - 4);
    if (name.size() >= 2 && (name.front() == '\'' || name.front() == '"')) name = name.substr(1, name.size() - 2);
    if (!name.ends_with(".woff2")) return "";
    return "url(data:font/woff2;base64," + base64(katex::file(name)) + ") format('woff2')";
}

std::string build_style() {
    const std::string_view css = katex::file("katex.min.css");
    std::string out;
    std::size_t pos = 0;
    while (true) {
        const std::size_t src = css.find("src:", pos);
        if (src == std::string_view::npos) break;
        const std::size_t end = css.find_first_of(";}", src);
        if (end == std::string_view::npos) throw std::logic_error("katex.min.css: a src: list without its end");
        out.append(css.substr(pos, src + 4 - pos));
        // The entries are separated by commas; none of them holds one.
        std::string sources;
        std::size_t start = src + 4;
        while (start < end) {
            const std::size_t comma = std::min(css.find(',', start), end);
            const std::string entry = inline_source(css.substr(start, comma - start));
            if (!entry.empty()) sources += (sources.empty() ? "" : ",") + entry;
            start = comma + 1;
        }
        if (sources.empty()) throw std::logic_error("katex.min.css: a font without a WOFF2 file");
        out += sources;
        pos = end;
    }
    out.append(css.substr(pos));
    for (std::size_t at = out.find("url("); at != std::string::npos; at = out.find("url(", at + 4)) {
        if (out.compare(at + 4, 5, "data:") != 0) {
            throw std::logic_error("katex.min.css names a file outside @font-face src: " + out.substr(at, 60));
        }
    }
    return out;
}

} // namespace

std::string base64(std::string_view bytes) {
    static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                           static_cast<unsigned char>(bytes[i + 2]);
        for (const int shift : {18, 12, 6, 0}) out += digits[(v >> shift) & 0x3F];
    }
    if (i < bytes.size()) {
        const bool two = i + 1 < bytes.size();
        const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | (two ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0u);
        out += digits[(v >> 18) & 0x3F];
        out += digits[(v >> 12) & 0x3F];
        out += two ? digits[(v >> 6) & 0x3F] : '=';
        out += '=';
    }
    return out;
}

const std::string& katex_style() {
    static const std::string style = build_style();
    return style;
}

std::string_view katex_script() { return katex::file("katex.min.js"); }

} // namespace qtutor
