#pragma once

#include <nlohmann/json.hpp>

#include "qtutor/core/model/solution.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "qtutor/catalog/phrase_source.hpp"

namespace qtutor {

// A worked solution as data: "kind", "section", "title", "given" {text, latex,
// ascii}, "steps" [{phrase_key, phrase, text, latex, ascii, steps}], "answer"
// {shape, text, latex, ascii, value, exact, approximate} and "notes" (like
// steps). Math that a step lacks is null. "value" holds numbers by shape (a
// number; the angle in degrees; 4 or 3 numbers; 3 rows of 3; {real, vector});
// "exact" the same shape with ASCII textbook strings ("sqrt(2)/2"), decimals for
// approximate values, and "approximate" says whether any value is one.
// Throws std::logic_error for an unknown phrase key or values that do not fit the shape.
nlohmann::json solution_json(const Solution& solution, const PrintOptions& options = {},
                             const PhraseSource& phrases = catalog_phrase);

} // namespace qtutor
