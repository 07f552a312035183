#pragma once

#include <string>
#include <string_view>

namespace qtutor {

// Text with the characters that would start Markdown inline syntax or an
// HTML entity (\ ` * _ [ ] < > $ | & ~, and pandoc's superscript ^) escaped;
// newlines become spaces. For user text (names, titles), which keeps every
// character as written.
std::string markdown_inline_text(std::string_view text);

// LaTeX math (as the LaTeX printer or content/ writes it, without $…$) as one
// Markdown $…$ span that pandoc (tex_math_dollars), markdown-it with KaTeX and a
// CommonMark/GFM renderer without math all pass on verbatim, and that LaTeX and
// KaTeX typeset as the original: no backslash before ASCII punctuation (which
// CommonMark would take as an escape: \\ is \cr, \| \Vert, \{ \lbrace, \, \thinspace,
// …; rows spaced by \\[…] get \arraystretch instead), no | (a GFM table cell's
// end: \vert), no _ or * that could open emphasis, no < or & that could start
// HTML or an entity, no ]( that could make a link, no space inside the dollars;
// \allowbreak is left out (MathJax 3 does not know it).
std::string markdown_math(std::string_view latex);

// qtutor's own words (step phrases, prompts, captions) for Markdown: the
// Unicode mathematics in them (q₁, θ, v⃗, √, −; see text_and_math) as
// markdown_math spans, the words between escaped by markdown_inline_text.
std::string markdown_text(std::string_view text);

} // namespace qtutor
