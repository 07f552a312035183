#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace qtutor {

// Text for LaTeX's text mode (and inside \text{…}): the specials \ { } $ & # ^ _ ~ %
// (and < > |, which OT1 fonts get wrong) become their commands, and the Unicode
// mathematics phrases use (q₁, N(q) = a², θ, √, ·, q̃) becomes inline math, so
// that the result compiles with pdflatex. Other characters pass through.
std::string latex_text(std::string_view text);

// A piece of text: words as written, or mathematics in LaTeX (without $…$).
struct TextRun {
    bool math = false;
    std::string text;
};

// The text cut into runs of words and of the Unicode mathematics that latex_text
// sets as inline math (each run of it converted to LaTeX, as latex_text writes
// it between $…$): the one reading of that mathematics for every format.
std::vector<TextRun> text_and_math(std::string_view text);

} // namespace qtutor
