#include "qtutor/cli/roster.hpp"

#include <map>

#include <fmt/format.h>

#include "qtutor/cli/csv_rows.hpp"
#include "qtutor/core/errors.hpp"

namespace qtutor::cli {

std::vector<RosterEntry> read_roster(const std::filesystem::path& path) {
    std::vector<RosterEntry> roster;
    std::map<std::string, unsigned> first_line_of;
    read_csv_rows<2>(path, {"id", "name"}, [&](unsigned line, CsvFields<2>& fields) {
        auto& [id, name] = fields;
        if (id.empty()) throw Error(fmt::format("{}:{}: empty student id", path.string(), line));
        const auto [it, inserted] = first_line_of.emplace(id, line);
        if (!inserted) {
            throw Error(fmt::format("{}:{}: duplicate student id '{}' (first on line {})", path.string(), line, id,
                                    it->second));
        }
        roster.push_back({std::move(id), std::move(name)});
    });
    if (roster.empty()) throw Error(fmt::format("{}: the roster has no students", path.string()));
    return roster;
}

} // namespace qtutor::cli
