#pragma once

#include <span>
#include <string_view>

namespace qtutor::katex {

// The bytes of one KaTeX file, named by its path in Debian's
// /usr/share/javascript/katex ("katex.min.js", "katex.min.css",
// "fonts/KaTeX_Main-Regular.woff2"), embedded at build time. Throws
// std::logic_error for a name that is not embedded (a bug, not a user error).
std::string_view file(std::string_view name);

// The names of every embedded file, sorted as the build found them.
std::span<const std::string_view> names();

} // namespace qtutor::katex
