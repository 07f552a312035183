#pragma once

#include <string>

namespace qtutor {

// A student of a class list: the id that names their sheet, answers and grades,
// and their name as the roster writes it (may be empty).
struct Student {
    std::string id;
    std::string name;
};

} // namespace qtutor
