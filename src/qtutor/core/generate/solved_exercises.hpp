#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/core/model/exercise.hpp"
#include "qtutor/core/model/solution.hpp"

namespace qtutor {

// An exercise of a sheet with its worked solution (solve(exercise.problem)).
struct SolvedExercise {
    Exercise exercise;
    Solution solution;
    int points = 1; // its worth on the sheet: its kind's default, or the teacher's (PointsRule)
};

// The worked solution of a problem told as the word problem `story` (KindSpec::story):
// `qtutor solve`'s solution with the step that maps the story onto the kind first,
// the phrase "story.<story>" with the given operands as its math. No story: solve(problem).
Solution solve_told(const Problem& problem, std::string_view story);

// The exercises generate_exercises makes from these arguments, each with the
// solution `qtutor solve` gives, in the same order. Throws what
// generate_exercises and solve throw.
std::vector<SolvedExercise> solved_exercises(const std::vector<SectionPlan>& plan, const GeneratorSpec& spec,
                                             std::uint64_t seed);
std::vector<SolvedExercise> solved_exercises(const std::vector<std::string>& section_slugs, int count_per_section,
                                             Difficulty difficulty, const GeneratorSpec& spec, std::uint64_t seed);

} // namespace qtutor
