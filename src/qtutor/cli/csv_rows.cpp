#include "qtutor/cli/csv_rows.hpp"

#include <fstream>
#include <tuple>

#include <fmt/format.h>

// One thread: the asynchronous reader buys nothing for roster-sized files.
#define CSV_IO_NO_THREAD
// The library copies file names with strncpy into a buffer of the same size
// and terminates them itself; GCC's truncation warning about it is noise.
#pragma GCC diagnostic push
#if defined(__GNUC__) && !defined(__clang__) // clang has no such warning (the fuzzers are built with it)
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#endif
#include <libfccp/csv.h>
#pragma GCC diagnostic pop

#include "qtutor/core/base/errors.hpp"
#include "qtutor/render/text/csv_text.hpp"

namespace qtutor::cli {

namespace {

// What is wrong with a row the library refused, without the file and line it
// names itself (the caller's message has them).
std::string row_problem(const io::error::base& e) {
    if (dynamic_cast<const io::error::too_few_columns*>(&e)) return "too few fields";
    if (dynamic_cast<const io::error::too_many_columns*>(&e)) return "too many fields";
    if (dynamic_cast<const io::error::escaped_string_not_closed*>(&e)) {
        return "a quoted field is not closed (a quote inside quotes is written \"\"; a field cannot span lines)";
    }
    return e.what();
}

// Errors of one row, after which the next row can still be read; the others
// (a line longer than the library's buffer) stop the reading.
bool is_row_error(const io::error::base& e) {
    return dynamic_cast<const io::error::too_few_columns*>(&e) || dynamic_cast<const io::error::too_many_columns*>(&e) ||
           dynamic_cast<const io::error::escaped_string_not_closed*>(&e);
}

} // namespace

template <std::size_t N>
void read_csv_rows(std::istream& in, const std::string& name, const std::array<std::string, N>& columns,
                   const std::function<void(unsigned line, CsvFields<N>& fields)>& on_row,
                   const std::function<void(unsigned line, const std::string& message)>& on_bad_row) {
    try {
        io::CSVReader<N, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>, io::throw_on_overflow,
                      io::empty_line_comment>
            reader(name, in);
        std::apply([&](const auto&... names) { reader.read_header(io::ignore_extra_column, names...); }, columns);
        CsvFields<N> fields;
        for (;;) {
            bool more = false;
            try {
                more = std::apply([&](auto&... f) { return reader.read_row(f...); }, fields);
            } catch (const io::error::base& e) {
                if (!on_bad_row || !is_row_error(e)) throw;
                on_bad_row(reader.get_file_line(), row_problem(e));
                continue;
            }
            if (!more) break;
            // A ' that guards a formula (render/text/csv_text.hpp) is not part of the text.
            for (auto& f : fields) {
                if (const std::string_view text = csv_unguarded(f); text.size() != f.size()) f.erase(0, 1);
            }
            on_row(reader.get_file_line(), fields);
        }
    } catch (const io::error::base& e) {
        // The library's messages already name the file, the line and the column.
        throw Error(e.what());
    }
}

template <std::size_t N>
void read_csv_rows(const std::filesystem::path& path, const std::array<std::string, N>& columns,
                   const std::function<void(unsigned line, CsvFields<N>& fields)>& on_row,
                   const std::function<void(unsigned line, const std::string& message)>& on_bad_row) {
    if (!std::filesystem::is_regular_file(path)) throw Error(fmt::format("{}: no such file", path.string()));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(fmt::format("{}: cannot be opened", path.string()));
    read_csv_rows<N>(in, path.string(), columns, on_row, on_bad_row);
}

template void read_csv_rows<2>(std::istream&, const std::string&, const std::array<std::string, 2>&,
                               const std::function<void(unsigned, CsvFields<2>&)>&,
                               const std::function<void(unsigned, const std::string&)>&);
template void read_csv_rows<3>(std::istream&, const std::string&, const std::array<std::string, 3>&,
                               const std::function<void(unsigned, CsvFields<3>&)>&,
                               const std::function<void(unsigned, const std::string&)>&);
template void read_csv_rows<2>(const std::filesystem::path&, const std::array<std::string, 2>&,
                               const std::function<void(unsigned, CsvFields<2>&)>&,
                               const std::function<void(unsigned, const std::string&)>&);
template void read_csv_rows<3>(const std::filesystem::path&, const std::array<std::string, 3>&,
                               const std::function<void(unsigned, CsvFields<3>&)>&,
                               const std::function<void(unsigned, const std::string&)>&);

} // namespace qtutor::cli
