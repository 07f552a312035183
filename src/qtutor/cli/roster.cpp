#include "qtutor/cli/roster.hpp"

#include <fstream>
#include <map>

#include <fmt/format.h>

#include "qtutor/cli/csv_rows.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/render/key/field_limits.hpp"

namespace qtutor::cli {

std::vector<Student> read_roster(std::istream& in, const std::string& file_name, Encoding encoding) {
    std::vector<Student> roster;
    std::map<std::string, unsigned> first_line_of;
    read_csv_rows<2>(in, file_name, {"id", "name"}, [&](unsigned line, CsvFields<2>& fields) {
        auto& [id, name] = fields;
        field_to_utf8(id, encoding, file_name, line, "id");
        field_to_utf8(name, encoding, file_name, line, "name");
        if (id.empty()) throw Error(fmt::format("{}:{}: empty student id", file_name, line));
        const std::string where = fmt::format("{}:{}: the", file_name, line);
        check_length(id, max_id_length, where + " id");
        check_length(name, max_name_length, where + " name");
        const auto [it, inserted] = first_line_of.emplace(id, line);
        if (!inserted) {
            throw Error(fmt::format("{}:{}: duplicate student id '{}' (first on line {})", file_name, line, id,
                                    it->second));
        }
        roster.push_back({std::move(id), std::move(name)});
    });
    if (roster.empty()) throw Error(fmt::format("{}: the roster has no students", file_name));
    return roster;
}

std::vector<Student> read_roster(const std::filesystem::path& path, Encoding encoding) {
    if (!std::filesystem::is_regular_file(path)) throw Error(fmt::format("{}: no such file", path.string()));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(fmt::format("{}: cannot be opened", path.string()));
    return read_roster(in, path.string(), encoding);
}

} // namespace qtutor::cli
