#pragma once

#include <cstdint>
#include <string>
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

// The exercises generate_exercises makes from these arguments, each with the
// solution `qtutor solve` gives, in the same order. Throws what
// generate_exercises and solve throw.
std::vector<SolvedExercise> solved_exercises(const std::vector<SectionPlan>& plan, const GeneratorSpec& spec,
                                             std::uint64_t seed);
std::vector<SolvedExercise> solved_exercises(const std::vector<std::string>& section_slugs, int count_per_section,
                                             Difficulty difficulty, const GeneratorSpec& spec, std::uint64_t seed);

} // namespace qtutor
