#pragma once

#include <string>
#include <string_view>

namespace qtutor {

// The short phrases that name what a step does, read from content/phrases.json
// (embedded at build time). Throws std::logic_error for a key that is missing:
// a solver used a phrase nobody wrote, which the tests catch.
std::string_view phrase(std::string_view key);

// Whether content/phrases.json has the key.
bool has_phrase(std::string_view key);

} // namespace qtutor
