// Word problems (issue 16): the section word-problems of content/sections.json, whose
// stories tell exercises of existing kinds. Each story generates at every level; its
// worked solution is the kind's solution of the same operands with the story's mapping
// step first, and its answer the plain computation of those operands; the mapping step
// carries the drawn numbers; and a hand-worked example (the robot joint turning 90°
// about x, then 90° about z) prints as written out below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/catalog/phrase_catalog.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/generate/solved_exercises.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "qtutor/render/solution/prompt_renderer.hpp"
#include "qtutor/render/solution/text_renderer.hpp"

namespace qtutor {
namespace {

std::vector<Number> quaternion_values(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }

std::vector<Number> vector_values(const Vec3& v) { return {v.x, v.y, v.z}; }

std::vector<Number> matrix_values(const Matrix3& m) {
    std::vector<Number> values;
    for (const auto& row : m.rows) values.insert(values.end(), row.begin(), row.end());
    return values;
}

// The answer of the kind's exercise from the plain computations, written here per kind.
std::vector<Number> plain_answer(const Problem& p) {
    switch (p.kind) {
        case Kind::Compose:
            return quaternion_values(rotation_quaternion(*p.axis2, *p.angle2) * rotation_quaternion(*p.axis, *p.angle));
        case Kind::Rotate: return vector_values(rotate(rotation_quaternion(*p.axis, *p.angle), *p.vector));
        case Kind::Rotation: return quaternion_values(rotation_quaternion(*p.axis, *p.angle));
        case Kind::Matrix: return matrix_values(rotation_matrix(p.quaternions.at(0)));
        default: ADD_FAILURE() << "no story tells " << kind_info(p.kind).name; return {};
    }
}

// Exact values equal; approximate ones (general angles) equal to rounding.
void expect_same_values(const std::vector<Number>& got, const std::vector<Number>& want, const std::string& what) {
    ASSERT_EQ(got.size(), want.size()) << what;
    for (std::size_t i = 0; i < got.size(); ++i) {
        ASSERT_EQ(got[i].is_exact(), want[i].is_exact()) << what << " value " << i;
        if (got[i].is_exact()) {
            EXPECT_TRUE(got[i] == want[i]) << what << " value " << i;
        } else {
            EXPECT_NEAR(got[i].to_double(), want[i].to_double(), 1e-12 * std::max(1.0, std::fabs(want[i].to_double())))
                << what << " value " << i;
        }
    }
}

std::string degrees_text(const Angle& angle) { return std::to_string(std::llround(angle.degrees.to_double())) + "°"; }

const SectionSpec& word_problems() { return section("word-problems"); }

TEST(WordProblems, TheSectionTellsFourStoriesOfKindsOtherSectionsTeach) {
    const SectionSpec& s = word_problems();
    EXPECT_TRUE(s.optional);
    EXPECT_EQ(s.title, "Word problems");
    std::vector<std::string> stories;
    for (const KindSpec& k : s.kinds) {
        stories.push_back(k.story);
        EXPECT_NE(section_of(k.kind).slug, "word-problems") << k.story;
        // Worth what its kind is worth where it is taught.
        EXPECT_EQ(k.points, section_of(k.kind).find_kind(k.kind)->points) << k.story;
        EXPECT_TRUE(has_phrase("story." + k.story)) << k.story;
        EXPECT_EQ(find_story(k.story), &k);
    }
    EXPECT_EQ(stories, (std::vector<std::string>{"robot-joint", "drone-boom", "camera-gimbal", "satellite-attitude"}));
    EXPECT_EQ(s.kinds[0].kind, Kind::Compose);
    EXPECT_EQ(s.kinds[1].kind, Kind::Rotate);
    EXPECT_EQ(s.kinds[2].kind, Kind::Rotation);
    EXPECT_EQ(s.kinds[3].kind, Kind::Matrix);
    // A kind name still selects the section that teaches it, and `all` leaves the stories out.
    EXPECT_EQ(resolve_sections({"compose"}, generator_spec()), (std::vector<std::string>{"compose"}));
    EXPECT_EQ(resolve_sections({"rotate"}, generator_spec()), (std::vector<std::string>{"rotate"}));
    for (const std::string& selector : resolve_sections({"all"}, generator_spec())) EXPECT_NE(selector, "word-problems");
    EXPECT_EQ(find_story("no-such-story"), nullptr);
}

TEST(WordProblems, EachStoryGeneratesAtEveryLevelAndIsSolvedAsItsKindWithTheMappingFirst) {
    for (const Difficulty d : all_difficulties) {
        const auto solved = solved_exercises({"word-problems"}, 8, d, generator_spec(), 2026);
        ASSERT_EQ(solved.size(), 8U);
        std::set<std::string> told;
        for (std::size_t i = 0; i < solved.size(); ++i) {
            const Exercise& e = solved[i].exercise;
            const KindSpec& story = word_problems().kinds[i % 4];
            EXPECT_EQ(e.section, "word-problems");
            EXPECT_EQ(e.story, story.story) << e.id;
            EXPECT_EQ(e.problem.kind, story.kind) << e.id;
            EXPECT_EQ(solved[i].points, story.points) << e.id;
            told.insert(e.story);
            // The kind's own solution of the same operands, after the one mapping step.
            const Solution alone = solve(e.problem);
            const Solution& s = solved[i].solution;
            ASSERT_EQ(s.steps.size(), alone.steps.size() + 1) << e.id;
            EXPECT_EQ(s.steps[0].phrase, "story." + e.story);
            ASSERT_TRUE(s.steps[0].math) << e.id;
            EXPECT_EQ(print(s.steps[0].math, Syntax::Unicode), print(alone.given, Syntax::Unicode)) << e.id;
            EXPECT_TRUE(s.steps[0].substeps.empty());
            for (std::size_t k = 0; k < alone.steps.size(); ++k) EXPECT_EQ(s.steps[k + 1].phrase, alone.steps[k].phrase);
            expect_same_values(s.answer.values, alone.answer.values, e.id);
            expect_same_values(s.answer.values, plain_answer(e.problem), e.id);
            // The prompt is the story's, in its words, with the kind's operands filled in.
            const std::string prompt = render_prompt(e, PromptSyntax::Unicode);
            EXPECT_EQ(prompt.find('{'), std::string::npos) << prompt;
            EXPECT_NE(std::string(prompt_template(e)), std::string(prompt_template(e.problem.kind, 0)));
        }
        EXPECT_EQ(told.size(), 4U) << difficulty_name(d);
    }
}

TEST(WordProblems, TheMappingStepCarriesTheDrawnNumbers) {
    for (const Difficulty d : all_difficulties) {
        for (const SolvedExercise& item : solved_exercises({"word-problems"}, 4, d, generator_spec(), 7)) {
            // The lines of the first step, as the terminal, `check --show-steps` and practice hints print it.
            const std::string first = render_text_steps(item.solution).at(0);
            EXPECT_EQ(first.rfind("1. ", 0), 0U) << first;
            const Problem& p = item.exercise.problem;
            const std::string prompt = render_prompt(item.exercise, PromptSyntax::Unicode);
            for (const auto* angle : {&p.angle, &p.angle2}) {
                if (!*angle) continue;
                EXPECT_NE(first.find(degrees_text(**angle)), std::string::npos) << first;
                EXPECT_NE(prompt.find(degrees_text(**angle)), std::string::npos) << prompt;
            }
            if (p.kind == Kind::Matrix) {
                // The attitude quaternion, as the prompt gives it.
                const std::string q = prompt.substr(prompt.find("q = ") + 4, prompt.find(']') - prompt.find("q = ") - 3);
                EXPECT_NE(first.find(q), std::string::npos) << first << " lacks " << q;
            }
        }
    }
}

// Written out by hand: the robot joint turns 90° about x, then 90° about z.
// q₁ = [cos 45°, sin 45° (1, 0, 0)] = [√2/2, √2/2, 0, 0], q₂ = [√2/2, 0, 0, √2/2];
// q₂q₁ = [a₂a₁ − v⃗₂ • v⃗₁, a₂v⃗₁ + a₁v⃗₂ + v⃗₂ × v⃗₁] = [1/2 − 0, (1/2, 0, 0) + (0, 0, 1/2) + (0, 1/2, 0)]
// = [1/2, 1/2, 1/2, 1/2] (v⃗₂ × v⃗₁ = (0, 0, √2/2) × (√2/2, 0, 0) = (0, 1/2, 0)).
TEST(WordProblems, GoldenRobotJointNinetyAboutXThenNinetyAboutZ) {
    const Exercise e{"word-problems-1", "word-problems", read_problem(Kind::Compose, {"x-axis", "90", "z-axis", "90"}), 0,
                     "robot-joint"};
    EXPECT_EQ(render_prompt(e, PromptSyntax::Unicode),
              "A robot's wrist joint turns first by 90° about the axis (1, 0, 0) of the workshop frame, then by 90° about "
              "the axis (0, 0, 1) of the same frame. Find the one rotation quaternion that takes the wrist from where it "
              "started to where it ends.");
    const Solution s = solve_told(e.problem, e.story);
    const std::string text = render_text(s);
    // Phrases wrap at 80 columns; the math line below is the drawn operands.
    EXPECT_NE(text.find("\n1. The wrist's two turns are about axes fixed in one frame, so they are two\n"
                        "   rotations in turn: q₁, of θ₁ about v⃗₁, first, then q₂, of θ₂ about v⃗₂, and\n"
                        "   the one rotation is their composition q = q₂q₁\n"
                        "   θ₁ = 90°, v⃗₁ = (1, 0, 0), θ₂ = 90°, v⃗₂ = (0, 0, 1)\n2. "),
              std::string::npos)
        << text;
    EXPECT_EQ(s.answer.values, (std::vector<Number>{Number(Rational(1, 2)), Number(Rational(1, 2)), Number(Rational(1, 2)),
                                                    Number(Rational(1, 2))}));
    EXPECT_NE(text.find("[1/2, 1/2, 1/2, 1/2]"), std::string::npos) << text;
    // Without a story the same operands give the kind's solution, one step shorter.
    EXPECT_EQ(solve_told(e.problem, "").steps.size() + 1, s.steps.size());
}

} // namespace
} // namespace qtutor
