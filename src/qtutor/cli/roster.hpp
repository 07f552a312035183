#pragma once

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "qtutor/core/model/student.hpp"

namespace qtutor::cli {

// Reads a roster CSV with the columns id and name (others ignored), in file
// order. Throws qtutor::Error naming the file and line for a missing column,
// an empty id, a duplicate id or an empty roster.
std::vector<Student> read_roster(const std::filesystem::path& path);

// As above, from a stream; `name` stands for the file in messages.
std::vector<Student> read_roster(std::istream& in, const std::string& name);

} // namespace qtutor::cli
