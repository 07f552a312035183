#include "qtutor/cli/sheet_plan.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <map>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "qtutor/cli/input_text.hpp"
#include "qtutor/core/base/errors.hpp"

namespace qtutor::cli {

namespace {

using nlohmann::json;

// Plans are a few hundred bytes; anything near this is not one.
constexpr std::uintmax_t max_plan_bytes = 1 << 20;
constexpr std::int64_t max_plan_axis_component = 100;

// A rotation angle a plan may allow, in whole degrees: a turn of at most 360°.
constexpr std::int64_t max_plan_angle = 360;

// The plan's fields, checked by path: every message names the file and the place.
class PlanFields {
public:
    explicit PlanFields(std::string_view file) : m_file(file) {}

    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw Error(fmt::format("{}: {}: {}", m_file, where, what));
    }

    // An object with no keys but these, so that a misspelt key is not silently ignored.
    void check_keys(const json& object, const std::string& where, std::initializer_list<std::string_view> keys) const {
        if (!object.is_object()) fail(where, "expected an object");
        for (const auto& item : object.items()) {
            if (std::find(keys.begin(), keys.end(), item.key()) == keys.end()) {
                std::string known;
                for (const std::string_view key : keys) known += fmt::format("{}\"{}\"", known.empty() ? "" : ", ", key);
                fail(where.empty() ? item.key() : where + "." + item.key(), "unknown key; a plan has " + known);
            }
        }
    }

    std::int64_t integer(const json& value, const std::string& where, std::int64_t min, std::int64_t max) const {
        if (!value.is_number_integer()) fail(where, fmt::format("expected a whole number from {} to {}", min, max));
        // A number beyond 64 bits reads as unsigned; both signs are checked as such.
        if (value.is_number_unsigned() && value.get<std::uint64_t>() > static_cast<std::uint64_t>(max)) {
            fail(where, fmt::format("{} is outside {} to {}", value.dump(), min, max));
        }
        const auto n = value.get<std::int64_t>();
        if (n < min || n > max) fail(where, fmt::format("{} is outside {} to {}", n, min, max));
        return n;
    }

    Difficulty difficulty(const json& value, const std::string& where) const {
        const auto level = value.is_string() ? difficulty_from_name(value.get<std::string>()) : std::nullopt;
        if (!level) fail(where, "expected \"easy\", \"medium\" or \"hard\"");
        return *level;
    }

    const json& list(const json& value, const std::string& where) const {
        if (!value.is_array() || value.empty()) fail(where, "expected a list that is not empty");
        return value;
    }

private:
    std::string_view m_file;
};

std::string at_index(const std::string& where, std::size_t index) { return fmt::format("{}[{}]", where, index); }

std::vector<std::int64_t> plan_angles(const PlanFields& fields, const json& value, const std::string& where) {
    std::vector<std::int64_t> angles;
    const json& list = fields.list(value, where);
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::int64_t angle = fields.integer(list[i], at_index(where, i), 1, max_plan_angle);
        if (std::find(angles.begin(), angles.end(), angle) != angles.end()) {
            fields.fail(at_index(where, i), fmt::format("{} is in the list twice", angle));
        }
        angles.push_back(angle);
    }
    return angles;
}

std::vector<std::array<std::int64_t, 3>> plan_axes(const PlanFields& fields, const json& value, const std::string& where) {
    std::vector<std::array<std::int64_t, 3>> axes;
    const json& list = fields.list(value, where);
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string place = at_index(where, i);
        if (!list[i].is_array() || list[i].size() != 3) {
            fields.fail(place, "expected an axis as three whole numbers, [1, 2, 2]");
        }
        std::array<std::int64_t, 3> axis{};
        for (std::size_t c = 0; c < 3; ++c) {
            axis[c] = fields.integer(list[i][c], at_index(place, c), -max_plan_axis_component, max_plan_axis_component);
        }
        if (axis == std::array<std::int64_t, 3>{0, 0, 0}) fields.fail(place, "(0, 0, 0) is no axis");
        axes.push_back(axis);
    }
    return axes;
}

} // namespace

SheetPlan parse_sheet_plan(std::string_view text, std::string_view file, const GeneratorSpec& spec) {
    const PlanFields fields(file);
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        // "[json.exception.parse_error.101] parse error at line 3, column 7: ..." without its tag.
        std::string what = e.what();
        if (const auto close = what.find("] "); close != std::string::npos) what.erase(0, close + 2);
        throw Error(fmt::format("{}: not valid JSON: {}", file, what));
    }
    if (!root.is_object()) throw Error(fmt::format("{}: a plan is a JSON object with \"sections\"", file));
    fields.check_keys(root, "", {"difficulty", "count", "points", "sections"});

    SheetPlan plan;
    if (root.contains("difficulty")) plan.difficulty = fields.difficulty(root["difficulty"], "difficulty");
    if (root.contains("count")) plan.count = static_cast<int>(fields.integer(root["count"], "count", 1, max_count_per_section));
    if (root.contains("points")) {
        plan.points.every = static_cast<int>(fields.integer(root["points"], "points", 1, max_exercise_points));
    }
    if (!root.contains("sections")) throw Error(fmt::format("{}: a plan needs \"sections\", the list of its sections", file));
    const json& sections = fields.list(root["sections"], "sections");

    std::map<std::string, std::string, std::less<>> placed; // section slug → where the plan put it
    for (std::size_t i = 0; i < sections.size(); ++i) {
        const std::string where = at_index("sections", i);
        const json& entry = sections[i];
        fields.check_keys(entry, where, {"section", "count", "difficulty", "points", "angles", "axes"});
        if (!entry.contains("section") || !entry["section"].is_string()) {
            fields.fail(where, "expected \"section\": a section, chapter number or kind, as --sections names them");
        }
        const std::string name = entry["section"].get<std::string>();
        std::vector<std::string> selectors;
        try {
            selectors = resolve_sections({name}, spec);
        } catch (const Error& e) {
            fields.fail(where + ".section", e.what());
        }
        SectionPlan settings{"", plan.count, plan.difficulty};
        if (entry.contains("count")) {
            settings.count = static_cast<int>(fields.integer(entry["count"], where + ".count", 1, max_count_per_section));
        }
        if (entry.contains("difficulty")) settings.difficulty = fields.difficulty(entry["difficulty"], where + ".difficulty");
        if (entry.contains("angles")) settings.angles = plan_angles(fields, entry["angles"], where + ".angles");
        if (entry.contains("axes")) settings.axes = plan_axes(fields, entry["axes"], where + ".axes");
        for (std::string& selector : selectors) {
            const SectionSelection selection = parse_section_selector(selector, spec);
            if (const auto earlier = placed.find(selection.slug); earlier != placed.end()) {
                fields.fail(where + ".section", fmt::format("'{}' puts section {} on the sheet a second time (after {})",
                                                            name, selection.slug, earlier->second));
            }
            placed.emplace(selection.slug, where);
            if (entry.contains("points")) {
                const int points =
                    static_cast<int>(fields.integer(entry["points"], where + ".points", 1, max_exercise_points));
                for (const Kind kind : selection.kinds) plan.points.set(kind, points);
            }
            settings.selector = std::move(selector);
            plan.sections.push_back(settings);
        }
    }
    return plan;
}

SheetPlan read_sheet_plan(const std::filesystem::path& file, const GeneratorSpec& spec) {
    const std::string name = file.string();
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error)) throw Error(fmt::format("{}: no such file", name));
    if (std::filesystem::file_size(file, error) > max_plan_bytes) {
        throw Error(fmt::format("{}: larger than a megabyte, which no plan is", name));
    }
    std::ifstream in(file, std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (!in && !in.eof()) throw Error(fmt::format("{}: cannot be read", name));
    check_utf8(text, name);
    return parse_sheet_plan(text, name, spec);
}

} // namespace qtutor::cli
