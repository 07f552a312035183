#pragma once

#include <string>

#include "qtutor/core/solution.hpp"
#include "qtutor/render/expr_printer.hpp"
#include "qtutor/render/phrase_source.hpp"

namespace qtutor {

// A worked solution for the terminal: a title line, "Given: …", the numbered
// steps ("1. phrase", the Unicode math indented below, substeps 1.1, 1.2
// further in), "Answer: …" and the notes. Phrases wrap at 80 columns; math
// lines are never wrapped. Throws std::logic_error for a phrase key the source
// does not know.
std::string render_text(const Solution& solution, const PrintOptions& options = {},
                        const PhraseSource& phrases = catalog_phrase);

} // namespace qtutor
