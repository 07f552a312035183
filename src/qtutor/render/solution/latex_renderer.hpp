#pragma once

#include <string>

#include "qtutor/core/model/solution.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "qtutor/catalog/phrase_source.hpp"

namespace qtutor {

// The steps of a worked solution for embedding in a LaTeX sheet: an enumerate
// of "phrase \\ \(math\)" items (substeps as nested enumerates), then
// "\textbf{Answer:} \(…\)" and the notes. Needs amsmath. Throws
// std::logic_error for a phrase key the source does not know.
std::string render_latex_fragment(const Solution& solution, const PrintOptions& options = {},
                                  const PhraseSource& phrases = catalog_phrase);

// A standalone article (amsmath and amssymb only, compiles with pdflatex): the
// title as a section, the given data, and the fragment.
std::string render_latex_document(const Solution& solution, const PrintOptions& options = {},
                                  const PhraseSource& phrases = catalog_phrase);

} // namespace qtutor
