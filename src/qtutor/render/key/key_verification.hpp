#pragma once

// An item of an answer key solved again and compared with what the key stores.
// Not a public interface.

#include <string>

#include "qtutor/render/key/key_fields.hpp"

namespace qtutor::detail {

// What an item keeps until its variant ends: the stored answer, to compare with a fresh solve.
struct PendingItem {
    KeyItem item;
    std::string path;
    json answer; // "shape", "value", "exact"
};

// The answer of the item's operands read back (no steps: only the answer is compared);
// Error with the item's path when they cannot be read or solved.
Answer solve_item(const std::string& file, const std::string& path, const KeyItem& item);

// The stored answer against a fresh solve: the same shape, numbers and exact values.
// Throws Error "FILE: PATH: ..." naming the value that differs.
void compare_stored_answer(const std::string& file, const PendingItem& pending, const Answer& fresh);

} // namespace qtutor::detail
