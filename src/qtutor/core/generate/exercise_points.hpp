#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/core/model/kind.hpp"

namespace qtutor {

// What an exercise is worth, as the teacher sets it over the defaults of
// content/sections.json: one number for every exercise, and numbers for kinds
// or sections, which win over it.
struct PointsRule {
    std::optional<int> every;
    std::vector<std::pair<Kind, int>> by_kind;

    // The points of an exercise of `kind` whose default is `kind_default`.
    int points_for(Kind kind, int kind_default) const;
    // Sets the kind's points, replacing what it had.
    void set(Kind kind, int points);
};

// The most an exercise may be worth.
inline constexpr int max_exercise_points = 100;

// `--points` as typed: "3" (every exercise), "product=8" or "rotation=12" (a
// kind, a section or a chapter number, as --sections names them), or a mix,
// "2,rotate=6". Throws qtutor::Error naming the entry that is not one of
// these or a number outside 1..100; a later entry wins over an earlier one.
PointsRule parse_points(const std::vector<std::string>& entries, const GeneratorSpec& spec);

// The first kind among `sections`
// whose points under `rule` do not split into whole points for each component
// (component_points_unit), with those points; nothing when all do. The Moodle
// bank needs whole points for each box.
std::optional<std::pair<Kind, int>> unsplittable_points(const PointsRule& rule, const std::vector<SectionPlan>& sections,
                                                         const GeneratorSpec& spec);

} // namespace qtutor
