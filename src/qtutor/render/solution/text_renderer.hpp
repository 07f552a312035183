#pragma once

#include <string>
#include <vector>

#include "qtutor/core/model/solution.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "qtutor/catalog/phrase_source.hpp"

namespace qtutor {

// A worked solution for the terminal: a title line, "Given: …", the numbered
// steps ("1. phrase", the Unicode math indented below, substeps 1.1, 1.2
// further in), "Answer: …" and the notes. Phrases wrap at 80 columns; math
// lines are never wrapped. Throws std::logic_error for a phrase key the source
// does not know.
std::string render_text(const Solution& solution, const PrintOptions& options = {},
                        const PhraseSource& phrases = catalog_phrase);

// The steps of render_text one at a time, in the order it prints them (1., 2.,
// 2.1, 2.2, 3.): each block is exactly the lines render_text prints for that
// step, without its substeps, so that `qtutor practice` hints are the steps
// `qtutor solve` shows. Throws like render_text.
std::vector<std::string> render_text_steps(const Solution& solution, const PrintOptions& options = {},
                                           const PhraseSource& phrases = catalog_phrase);

} // namespace qtutor
