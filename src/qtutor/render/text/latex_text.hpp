#pragma once

#include <string>
#include <string_view>

namespace qtutor {

// Text for LaTeX's text mode (and inside \text{…}): the specials \ { } $ & # ^ _ ~ %
// (and < > |, which OT1 fonts get wrong) become their commands, and the Unicode
// mathematics phrases use (q₁, N(q) = a², θ, √, ·, q̃) becomes inline math, so
// that the result compiles with pdflatex. Other characters pass through.
std::string latex_text(std::string_view text);

} // namespace qtutor
