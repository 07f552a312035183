#pragma once

// A sheet plan file (doc/SHEETS.md "Plan files", schemas/sheet-plan.v1.schema.json):
// the sections of a sheet, each with its own count, level, points, angles and axes.

#include <filesystem>
#include <string_view>
#include <vector>

#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/generate/exercise_points.hpp"
#include "qtutor/core/generate/generator_spec.hpp"

namespace qtutor::cli {

struct SheetPlan {
    Difficulty difficulty = Difficulty::Medium; // the plan's default level
    int count = 2;                              // its default count per section
    std::vector<SectionPlan> sections;          // in the plan's order, as resolve_sections names them
    PointsRule points;
};

// Reads a plan from its text; `file` names it in messages. Throws qtutor::Error
// with one line naming the place: "plan.json:4:17: not valid JSON: ..." or
// "plan.json: sections[2].count: 80 is outside 1 to 50".
SheetPlan parse_sheet_plan(std::string_view text, std::string_view file, const GeneratorSpec& spec);

// The same from a file, which must be UTF-8 and at most a megabyte.
SheetPlan read_sheet_plan(const std::filesystem::path& file, const GeneratorSpec& spec);

} // namespace qtutor::cli
