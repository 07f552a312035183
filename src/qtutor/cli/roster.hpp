#pragma once

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "qtutor/cli/input_text.hpp"
#include "qtutor/core/model/student.hpp"

namespace qtutor::cli {

// Reads a roster CSV with the columns id and name (others ignored), in file
// order. Throws qtutor::Error naming the file and line for a missing column,
// an empty id, a duplicate id, an id or name longer than a key may hold
// (render/key/field_limits.hpp), text that is not UTF-8 (unless the roster is
// read as Latin-1), or an empty roster.
std::vector<Student> read_roster(const std::filesystem::path& path, Encoding encoding = Encoding::Utf8);

// As above, from a stream; `name` stands for the file in messages.
std::vector<Student> read_roster(std::istream& in, const std::string& name, Encoding encoding = Encoding::Utf8);

} // namespace qtutor::cli
