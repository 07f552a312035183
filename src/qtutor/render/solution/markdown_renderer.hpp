#pragma once

#include <string>

#include "qtutor/core/model/solution.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "qtutor/catalog/phrase_source.hpp"

namespace qtutor {

// A worked solution as GitHub-style Markdown: a "##" title, the given data,
// the steps as a numbered list with LaTeX math in $…$ (markdown_math; substeps as
// nested lists), "**Answer:**" and the notes. \allowbreak is left out (MathJax 3
// does not know it). Throws std::logic_error for a phrase key the source does not know.
std::string render_markdown(const Solution& solution, const PrintOptions& options = {},
                            const PhraseSource& phrases = catalog_phrase);

// One expression as a Markdown $…$ span, as render_markdown writes its math: LaTeX
// without \allowbreak (MathJax 3 does not know it), made safe by markdown_math.
std::string markdown_formula(const Expr& e, const PrintOptions& options = {});

// The steps, "**Answer:**" and the notes of render_markdown, without its title
// and given data: for embedding under an exercise whose prompt states them.
// Throws like render_markdown.
std::string render_markdown_fragment(const Solution& solution, const PrintOptions& options = {},
                                     const PhraseSource& phrases = catalog_phrase);

} // namespace qtutor
