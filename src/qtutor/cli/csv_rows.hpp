#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <string>

namespace qtutor::cli {

// Reads a CSV file with a header line (RFC 4180 quoting, UTF-8 BOM ignored,
// spaces around fields trimmed, extra columns ignored, columns in any order)
// and calls on_row(line_number, fields) for each row, fields in the order of
// `columns`. Throws qtutor::Error naming the file (and line) when the file
// cannot be read, a column is missing or a row is malformed.
void read_csv_rows(const std::filesystem::path& path, const std::array<std::string, 2>& columns,
                   const std::function<void(unsigned line, std::array<std::string, 2>& fields)>& on_row);

} // namespace qtutor::cli
