#include "qtutor/cli/csv_rows.hpp"

#include <fmt/format.h>

// One thread: the asynchronous reader buys nothing for roster-sized files.
#define CSV_IO_NO_THREAD
// The library copies file names with strncpy into a buffer of the same size
// and terminates them itself; GCC's truncation warning about it is noise.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#include <libfccp/csv.h>
#pragma GCC diagnostic pop

#include "qtutor/core/errors.hpp"

namespace qtutor::cli {

void read_csv_rows(const std::filesystem::path& path, const std::array<std::string, 2>& columns,
                   const std::function<void(unsigned line, std::array<std::string, 2>& fields)>& on_row) {
    if (!std::filesystem::is_regular_file(path)) throw Error(fmt::format("{}: no such file", path.string()));
    try {
        io::CSVReader<2, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>> reader(path.string());
        reader.read_header(io::ignore_extra_column, columns[0], columns[1]);
        std::array<std::string, 2> fields;
        while (reader.read_row(fields[0], fields[1])) on_row(reader.get_file_line(), fields);
    } catch (const io::error::base& e) {
        // The library's messages already name the file, the line and the column.
        throw Error(e.what());
    }
}

} // namespace qtutor::cli
