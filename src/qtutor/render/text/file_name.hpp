#pragma once

#include <string>
#include <string_view>

namespace qtutor {

// A file or folder name: ASCII letters, digits, '-', '_' and '.' and whole UTF-8
// characters kept, everything else '_'; never empty, never starting with '.' or
// '-', at most 64 bytes.
std::string safe_file_name(std::string_view text);

} // namespace qtutor
