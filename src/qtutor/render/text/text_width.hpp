#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace qtutor {

// Words of text filled into lines of at most width columns (a longer word gets
// a line of its own); the first line starts after first_prefix, the others
// after indent columns of spaces. Lines end with '\n'.
std::string wrap_words(std::string_view text, std::string_view first_prefix, std::size_t indent, std::size_t width);

// Two lines indented by two spaces: the text, and a caret under its character at
// byte `position` (after the end when position is past it), the column counted
// by display_width, so that accents and combining marks take none.
std::string text_with_caret(std::string_view text, std::size_t position);

} // namespace qtutor
