#pragma once

#include <string>
#include <string_view>

#include "qtutor/core/model/expr.hpp"
#include "qtutor/core/model/solution.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "qtutor/catalog/phrase_source.hpp"

namespace qtutor {

// TeX source as an element for the page's script to typeset with KaTeX:
// <span class="math">…</span> holding the TeX HTML-escaped, so that the page
// needs no $ delimiters and a page without its script still shows the TeX.
std::string html_math_tex(std::string_view tex);

// An expression as html_math_tex of its LaTeX (print with Syntax::Latex).
// Throws like print().
std::string html_math(const Expr& e, const PrintOptions& options = {});

// The worked solution for an HTML answer key: the steps as an ordered list
// (substeps as nested lists) inside <details class="steps" open>, so that the
// reader can fold them; each step its phrase and its formula (html_math) on a
// line of its own; then the answer paragraph and the notes. Phrases are
// HTML-escaped. Throws std::logic_error for a phrase key the source does not know.
std::string render_html_fragment(const Solution& solution, const PrintOptions& options = {},
                                 const PhraseSource& phrases = catalog_phrase);

} // namespace qtutor
