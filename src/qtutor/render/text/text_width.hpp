#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace qtutor {

// The number of terminal columns UTF-8 text takes: one per code point, none
// for combining marks (the accents of q̃, v̂, v⃗).
std::size_t display_width(std::string_view text);

// Words of text filled into lines of at most width columns (a longer word gets
// a line of its own); the first line starts after first_prefix, the others
// after indent columns of spaces. Lines end with '\n'.
std::string wrap_words(std::string_view text, std::string_view first_prefix, std::size_t indent, std::size_t width);

} // namespace qtutor
