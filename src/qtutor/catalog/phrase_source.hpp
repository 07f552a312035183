#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "qtutor/core/model/solution.hpp"

namespace qtutor {

// Where the renderers get the English text of a phrase key: the text, or
// nothing for a key it does not know. The default is content/phrases.json.
using PhraseSource = std::function<std::optional<std::string>(std::string_view key)>;

// The phrase of content/phrases.json (through phrase_catalog), or nothing.
std::optional<std::string> catalog_phrase(std::string_view key);

// The text of a step's phrase key ("" for an empty key). Throws
// std::logic_error naming the key when the source does not know it: a solver
// used a phrase nobody wrote.
std::string step_phrase(const PhraseSource& phrases, std::string_view key);

// The title of a solution: the phrase "kind.<name>", or the kind's summary
// (capitalized) when there is no such phrase.
std::string solution_title(const Solution& solution, const PhraseSource& phrases);

} // namespace qtutor
