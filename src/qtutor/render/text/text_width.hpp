#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace qtutor {

// Words of text filled into lines of at most width columns (a longer word gets
// a line of its own); the first line starts after first_prefix, the others
// after indent columns of spaces. Lines end with '\n'.
std::string wrap_words(std::string_view text, std::string_view first_prefix, std::size_t indent, std::size_t width);

// Text safe to show on a terminal: control characters (C0 but tab and newline,
// DEL, C1 U+0080-U+009F), which could move the cursor or, as OSC 52, write the
// clipboard, and bytes that are not UTF-8 are shown as \x1b, \u009b, \xff.
// Everything qtutor echoes of its input to a terminal passes through here.
std::string terminal_text(std::string_view text);

// How many columns of the text text_with_caret shows at most, "…" marking what is left out.
constexpr std::size_t caret_window = 80;

// Two lines indented by two spaces: the text (as terminal_text shows it, a tab
// as a space, and at most caret_window columns around the caret), and a caret
// under its character at byte `position` (after the end when position is past
// it), the column counted by display_width, so that accents and combining marks take none.
std::string text_with_caret(std::string_view text, std::size_t position);

} // namespace qtutor
