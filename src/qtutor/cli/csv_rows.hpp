#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <istream>
#include <string>

namespace qtutor::cli {

// The fields of one row, in the order the caller named the columns.
template <std::size_t N>
using CsvFields = std::array<std::string, N>;

// Reads a CSV file with a header line (RFC 4180 quoting on one line, UTF-8 BOM
// ignored, spaces around fields trimmed, blank lines skipped, extra columns
// ignored, columns in any order, a ' guarding a formula removed as
// render/text/csv_text.hpp writes it) and calls on_row(line_number, fields) for each
// row, fields in the order of `columns`. A malformed row (too few fields, an
// unclosed quote) goes to on_bad_row(line_number, message) when one is given, and
// reading goes on; without it, it is an error. Throws qtutor::Error naming the
// file (and line) when the file cannot be read, a column is missing, a line is
// too long, or a row is malformed and there is no on_bad_row. Instantiated for
// N = 2 and 3 (csv_rows.cpp).
template <std::size_t N>
void read_csv_rows(const std::filesystem::path& path, const std::array<std::string, N>& columns,
                   const std::function<void(unsigned line, CsvFields<N>& fields)>& on_row,
                   const std::function<void(unsigned line, const std::string& message)>& on_bad_row = {});

// As above, from a stream; `name` stands for the file in messages. The file
// version opens the file and reads it through this one.
template <std::size_t N>
void read_csv_rows(std::istream& in, const std::string& name, const std::array<std::string, N>& columns,
                   const std::function<void(unsigned line, CsvFields<N>& fields)>& on_row,
                   const std::function<void(unsigned line, const std::string& message)>& on_bad_row = {});

extern template void read_csv_rows<2>(std::istream&, const std::string&, const std::array<std::string, 2>&,
                                      const std::function<void(unsigned, CsvFields<2>&)>&,
                                      const std::function<void(unsigned, const std::string&)>&);
extern template void read_csv_rows<3>(std::istream&, const std::string&, const std::array<std::string, 3>&,
                                      const std::function<void(unsigned, CsvFields<3>&)>&,
                                      const std::function<void(unsigned, const std::string&)>&);
extern template void read_csv_rows<2>(const std::filesystem::path&, const std::array<std::string, 2>&,
                                      const std::function<void(unsigned, CsvFields<2>&)>&,
                                      const std::function<void(unsigned, const std::string&)>&);
extern template void read_csv_rows<3>(const std::filesystem::path&, const std::array<std::string, 3>&,
                                      const std::function<void(unsigned, CsvFields<3>&)>&,
                                      const std::function<void(unsigned, const std::string&)>&);

} // namespace qtutor::cli
