#include "qtutor/core/generate/exercise_points.hpp"

#include <charconv>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"

namespace qtutor {

namespace {

int points_number(std::string_view text, std::string_view entry) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
        throw Error("--points: '" + std::string(entry) + "' is not a number of points, KIND=N or SECTION=N");
    }
    if (value < 1 || value > max_exercise_points) {
        throw Error("--points: " + std::string(text) + " in '" + std::string(entry) + "' is outside 1 to " +
                    std::to_string(max_exercise_points));
    }
    return value;
}

} // namespace

void PointsRule::set(Kind kind, int points) {
    for (auto& [k, p] : by_kind) {
        if (k == kind) {
            p = points;
            return;
        }
    }
    by_kind.emplace_back(kind, points);
}

int PointsRule::points_for(Kind kind, int kind_default) const {
    for (const auto& [k, p] : by_kind) {
        if (k == kind) return p;
    }
    return every.value_or(kind_default);
}

PointsRule parse_points(const std::vector<std::string>& entries, const GeneratorSpec& spec) {
    PointsRule rule;
    for (const std::string& raw : entries) {
        const std::string_view entry = trim_entry(raw);
        const auto equals = entry.find('=');
        if (equals == std::string_view::npos) {
            rule.every = points_number(entry, entry);
            // A later number for every exercise wins over the kinds named before it.
            rule.by_kind.clear();
            continue;
        }
        const int points = points_number(trim_entry(entry.substr(equals + 1)), entry);
        const std::string name(trim_entry(entry.substr(0, equals)));
        if (name.empty() || name == "all") {
            throw Error("--points: '" + std::string(entry) + "' names no kind or section (write N alone for every exercise)");
        }
        std::vector<std::string> selectors;
        try {
            selectors = resolve_sections({name}, spec);
        } catch (const Error& e) {
            throw Error("--points: " + std::string(e.what()));
        }
        for (const std::string& selector : selectors) {
            for (const Kind kind : parse_section_selector(selector, spec).kinds) rule.set(kind, points);
        }
    }
    return rule;
}

std::optional<std::pair<Kind, int>> unsplittable_points(const PointsRule& rule, const std::vector<SectionPlan>& sections,
                                                         const GeneratorSpec& spec) {
    for (const SectionPlan& section : sections) {
        for (const Kind kind : parse_section_selector(section.selector, spec).kinds) {
            const int points = rule.points_for(kind, spec.kind_points(kind));
            if (!splits_into_whole_points(kind_info(kind).answer, points)) return std::pair{kind, points};
        }
    }
    return std::nullopt;
}

} // namespace qtutor
