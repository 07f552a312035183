// The levels a teacher recognises (issue 14): many sheets per level, every kind,
// measured on what the sheet prints (rationalized, so every denominator shows),
// not on the generator's own measure (core/generate/exercise_size).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/core/generate/exercise_size.hpp"
#include "qtutor/core/generate/solved_exercises.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "qtutor/render/solution/text_renderer.hpp"

namespace qtutor {
namespace {

// The caps of each level, as the issue and the README state them.
struct Caps {
    int surds;
    std::int64_t radicand;
    std::int64_t denominator;
    std::int64_t step_radicand;
    std::int64_t step_denominator;
};
constexpr Caps easy_caps{1, 50, 200, 100, 200};
constexpr Caps medium_caps{2, 300, 400, 400, 400};
constexpr Caps hard_caps{2, 6000, 3000, 10000, 10000};

const Caps& caps_of(Difficulty d) {
    return d == Difficulty::Easy ? easy_caps : d == Difficulty::Medium ? medium_caps : hard_caps;
}

std::vector<std::int64_t> numbers_after(const std::string& text, const std::regex& pattern) {
    std::vector<std::int64_t> found;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern); it != std::sregex_iterator(); ++it) {
        found.push_back(std::stoll((*it)[1].str()));
    }
    return found;
}

const std::regex root_of{"√(\\d+)"};
const std::regex over{"/(\\d+)"};

std::int64_t largest(const std::vector<std::int64_t>& values) {
    return values.empty() ? 1 : *std::max_element(values.begin(), values.end());
}

std::vector<std::string> all_slugs() {
    std::vector<std::string> slugs;
    for (const auto& section : generator_spec().sections) slugs.push_back(section.slug);
    return slugs;
}

// The angle a problem turns by, in degrees, or −1 when it turns nothing.
double turn_degrees(const Problem& p) {
    if (p.angle) return p.angle->degrees.to_double();
    if ((p.kind == Kind::Rotate || p.kind == Kind::Matrix) && !p.quaternions.empty()) {
        const double w = p.quaternions[0].w.to_double();
        return 2 * std::acos(std::clamp(w, -1.0, 1.0)) * 180 / 3.14159265358979323846;
    }
    return -1;
}

TEST(LevelCaps, HundredsOfExercisesPerLevelStayWithinTheLevelsCaps) {
    PrintOptions rationalized;
    rationalized.rationalize = true;
    for (const Difficulty d : all_difficulties) {
        const Caps& caps = caps_of(d);
        int exercises = 0, turns = 0, beyond_half_turn = 0;
        std::set<Kind> kinds;
        for (std::uint64_t seed = 1; seed <= 12; ++seed) {
            for (const SolvedExercise& item : solved_exercises(all_slugs(), 3, d, generator_spec(), seed)) {
                ++exercises;
                kinds.insert(item.exercise.problem.kind);
                const std::string where = std::string(difficulty_name(d)) + " seed " + std::to_string(seed) + " " +
                                          item.exercise.id;
                for (const Number& value : item.solution.answer.values) {
                    const std::string text = print(ex::num(value), Syntax::Unicode, rationalized);
                    const auto roots = numbers_after(text, root_of);
                    EXPECT_LE(std::set<std::int64_t>(roots.begin(), roots.end()).size(),
                              static_cast<std::size_t>(caps.surds))
                        << where << ": " << text;
                    EXPECT_LE(largest(roots), caps.radicand) << where << ": " << text;
                    EXPECT_LE(largest(numbers_after(text, over)), caps.denominator) << where << ": " << text;
                }
                const std::string steps = render_text(item.solution);
                EXPECT_LE(largest(numbers_after(steps, root_of)), caps.step_radicand) << where << "\n" << steps;
                EXPECT_LE(largest(numbers_after(steps, over)), caps.step_denominator) << where << "\n" << steps;
                const double turn = turn_degrees(item.exercise.problem);
                if (turn < 0) continue;
                ++turns;
                if (turn > 180 + 1e-9) ++beyond_half_turn;
            }
        }
        EXPECT_GE(exercises, 500) << difficulty_name(d);
        EXPECT_EQ(kinds.size(), all_kinds().size()) << difficulty_name(d) << ": every kind drawn";
        EXPECT_GT(turns, 100) << difficulty_name(d);
        if (d == Difficulty::Hard) {
            EXPECT_LE(beyond_half_turn * 4, turns) << "hard: at most a quarter of the rotations beyond 180°";
        } else {
            EXPECT_EQ(beyond_half_turn, 0) << difficulty_name(d) << ": no rotation beyond 180°";
        }
    }
}

// The issue's examples of what medium must not print.
TEST(LevelCaps, TheMonsterNumbersOfTheIssueAreNotMedium) {
    const LevelCaps& medium = generator_spec().range(Difficulty::Medium).caps;
    for (const auto& [kind, operands] : std::vector<std::pair<std::string, std::vector<std::string>>>{
             {"rotate", {"(-3,-3,2)", "150", "(1,0,0)"}},  // u′ = ((18 − 13√3)/44, (18 + 2√22 + 9√3)/44, …)
             {"rotate", {"(-3,-3,2)", "150", "(1,2,2)"}},
             {"rodrigues", {"(1,2,3)", "45"}}}) {
        const Solution solution = solve(read_problem(*kind_from_name(kind), operands));
        EXPECT_FALSE(within_caps(exercise_size(solution), medium)) << kind << " " << operands[0];
    }
    // and what it may: a normalized integer quaternion, one root.
    EXPECT_TRUE(within_caps(exercise_size(solve(read_problem(Kind::Normalize, {"[3,-5,7,2]"}))), medium));
}

} // namespace
} // namespace qtutor
