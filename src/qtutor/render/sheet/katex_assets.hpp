#pragma once

#include <string>
#include <string_view>

namespace qtutor {

// KaTeX's style sheet (katex.min.css, compiled into the program) with every
// font it names as a data: URI of its WOFF2 file (the WOFF and TrueType
// alternatives left out: every browser that runs KaTeX reads WOFF2), so that a
// page with it inline needs no other file. Built once. Throws std::logic_error
// when the style sheet names a file that was not embedded (a broken build).
const std::string& katex_style();

// KaTeX's script (katex.min.js), to inline into a page's <script>; the build
// has checked that it contains neither "</script" nor "<!--".
std::string_view katex_script();

// RFC 4648 base64 of the bytes, with padding and no line breaks.
std::string base64(std::string_view bytes);

} // namespace qtutor
