#pragma once

#include <string_view>

namespace qtutor {

// How a common mistake or a checker's note is explained to a student.
struct MistakeText {
    std::string_view name;     // a short title: "Product in the wrong order"
    std::string_view feedback; // what went wrong and the rule that was broken, in full sentences
};

// The name and feedback of a mistake key (mistakes.hpp) or note key
// (answer_checker.hpp), from the embedded content/mistakes.json, parsed once.
// Throws std::logic_error for a key the file lacks: a checker key nobody explained.
MistakeText mistake_text(std::string_view key);

// Whether content/mistakes.json explains the key.
bool has_mistake_text(std::string_view key);

} // namespace qtutor
