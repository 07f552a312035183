#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "qtutor/core/model/exercise.hpp"
#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/core/model/problem.hpp"
#include "qtutor/core/base/random.hpp"

namespace qtutor {

// Draws one non-degenerate problem of the kind from the difficulty's ranges:
// nonzero N(q) where it is divided by, nonzero axes, two non-parallel quaternions
// for an angle, and so on. `form` chooses rotate's operands (q or axis + angle);
// other kinds take only Standard (std::invalid_argument otherwise). Throws
// qtutor::Error when the ranges cannot give such a problem (bad content).
Problem draw_problem(Kind kind, Difficulty difficulty, const GeneratorSpec& spec, SplitMix64& rng,
                     OperandForm form = OperandForm::Standard);

// A text that is equal for two problems exactly when they are the same exercise
// (same kind and operands, exact values compared exactly).
std::string canonical_key(const Problem& problem);

// The most exercises one section of a sheet may have.
inline constexpr int max_count_per_section = 50;

// One section of a sheet as its plan sets it: how many exercises, at which level,
// and, for the sections that draw rotations, the angles (whole degrees) and the
// axes to draw them from instead of the level's. A sheet plan file holds these.
struct SectionPlan {
    std::string selector; // as resolve_sections writes it: "norm", "norm:length"
    int count = 2;
    Difficulty difficulty = Difficulty::Medium;
    std::vector<std::int64_t> angles{};
    std::vector<std::array<std::int64_t, 3>> axes{};

    friend bool operator==(const SectionPlan&, const SectionPlan&) = default;
};

// The same count and level for every section: what --sections, --count and --difficulty say.
std::vector<SectionPlan> uniform_plan(const std::vector<std::string>& section_selectors, int count_per_section,
                                      Difficulty difficulty);

// The exercises of a sheet planned section by section, as the overload below
// makes them for a uniform plan (the same exercises when the plan is uniform).
// A section's own angles and axes replace its level's (the level's caps still
// apply). Throws qtutor::Error as below, and for angles or axes given to a
// section that draws no rotation, or that no exercise of the level can use.
std::vector<Exercise> generate_exercises(const std::vector<SectionPlan>& plan, const GeneratorSpec& spec,
                                         std::uint64_t seed);

// The exercises of a sheet: for each section selector in the given order,
// count_per_section exercises cycling through its kinds, each with a prompt
// wording drawn from the seed. Each section draws from its own stream,
// SplitMix64(derive_seed(seed, slug)), so a section's exercises do not depend on
// which other sections are on the sheet. No problem appears twice. Throws
// qtutor::Error for an unknown or repeated section, a count below 1, or a
// section whose range has too few different exercises for the count.
std::vector<Exercise> generate_exercises(const std::vector<std::string>& section_slugs, int count_per_section,
                                         Difficulty difficulty, const GeneratorSpec& spec, std::uint64_t seed);

// A section and the kinds of it a sheet draws (all of them unless restricted).
struct SectionSelection {
    std::string slug;
    std::vector<Kind> kinds;
};

// Reads a section selector as resolve_sections writes it: "norm" (the whole
// section) or "norm:length" / "sums:add+combine" (only those kinds). Throws
// qtutor::Error naming an unknown section or a kind the section does not have.
SectionSelection parse_section_selector(std::string_view selector, const GeneratorSpec& spec);

// An entry of a comma-separated option as typed, without the spaces and tabs around it.
std::string_view trim_entry(std::string_view text);

// Turns what a user typed after --sections into section selectors for
// generate_exercises: section slugs ("product"), chapter numbers ("5.c"; "5" for
// 5.a–5.c), kind names ("length": its section, restricted to that kind),
// selectors ("norm:length") and "all". Keeps the order of first mention and
// merges what names the same section. Throws qtutor::Error for an unknown name
// (listing the valid ones) or an empty list.
std::vector<std::string> resolve_sections(const std::vector<std::string>& names, const GeneratorSpec& spec);

} // namespace qtutor
