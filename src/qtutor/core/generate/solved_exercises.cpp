#include "qtutor/core/generate/solved_exercises.hpp"

#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/solve/solve.hpp"

namespace qtutor {

Solution solve_told(const Problem& problem, std::string_view story) {
    Solution solution = solve(problem);
    if (!story.empty()) {
        solution.steps.insert(solution.steps.begin(), Step{"story." + std::string(story), solution.given, {}});
    }
    return solution;
}

namespace {

std::vector<SolvedExercise> solve_all(std::vector<Exercise> exercises, const GeneratorSpec& spec) {
    std::vector<SolvedExercise> solved;
    solved.reserve(exercises.size());
    for (auto& exercise : exercises) {
        Solution solution = solve_told(exercise.problem, exercise.story);
        const Kind kind = exercise.problem.kind;
        solved.push_back({std::move(exercise), std::move(solution), spec.kind_points(kind)});
    }
    return solved;
}

} // namespace

std::vector<SolvedExercise> solved_exercises(const std::vector<SectionPlan>& plan, const GeneratorSpec& spec,
                                             std::uint64_t seed) {
    return solve_all(generate_exercises(plan, spec, seed), spec);
}

std::vector<SolvedExercise> solved_exercises(const std::vector<std::string>& section_slugs, int count_per_section,
                                             Difficulty difficulty, const GeneratorSpec& spec, std::uint64_t seed) {
    return solve_all(generate_exercises(section_slugs, count_per_section, difficulty, spec, seed), spec);
}

} // namespace qtutor
