// solve_answer, the grader's answer without steps, against solve(): the same
// shape, values and forms for every kind, on generated sheets and random
// inputs, and the same MathError, message and all, for impossible problems.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "support/random_inputs.hpp"

namespace qtutor {
namespace {

using testing::RandomInputs;

// Exact values must be equal; approximate ones (general angles) equal to rounding.
void expect_same_answer(const Problem& problem, const std::string& what) {
    const Answer worked = solve(problem).answer;
    const Answer alone = solve_answer(problem);
    ASSERT_EQ(alone.shape, worked.shape) << what;
    ASSERT_EQ(alone.values.size(), worked.values.size()) << what;
    for (std::size_t i = 0; i < worked.values.size(); ++i) {
        const Number& a = alone.values[i];
        const Number& w = worked.values[i];
        EXPECT_EQ(a.is_exact(), w.is_exact()) << what << " value " << i;
        if (w.is_exact()) {
            EXPECT_TRUE(a == w) << what << " value " << i << ": " << a.to_double() << " vs " << w.to_double();
        } else {
            EXPECT_NEAR(a.to_double(), w.to_double(), 1e-12 * std::max(1.0, std::fabs(w.to_double()))) << what << " value " << i;
        }
    }
    EXPECT_EQ(alone.forms, worked.forms) << what;
    EXPECT_FALSE(alone.display) << what << ": the answer alone has no display";
}

TEST(SolveAnswer, EqualsTheWorkedSolutionsAnswerOnGeneratedSheets) {
    const GeneratorSpec& spec = generator_spec();
    std::vector<std::string> sections;
    for (const auto& section : spec.sections) sections.push_back(section.slug);
    int checked = 0;
    for (const Difficulty d : {Difficulty::Easy, Difficulty::Medium, Difficulty::Hard}) {
        for (std::uint64_t seed = 1; seed <= 12; ++seed) {
            for (const auto& exercise : generate_exercises(sections, 3, d, spec, seed)) {
                expect_same_answer(exercise.problem, exercise.id + " seed " + std::to_string(seed));
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 1000);
}

// Problems of every kind from random operands: fractions, roots, non-unit
// quaternions (normalized first by angle, rotate and matrix), general angles.
std::vector<Problem> random_problems(RandomInputs& random) {
    const Quaternion q1 = random.nonzero_quaternion();
    const Quaternion q2 = random.nonzero_quaternion();
    const Vec3 axis = random.axis();
    const Angle angle = random.angle();
    const Vec3 v = random.vector();
    const Number a = random.component();
    const Number b = random.component();
    return {
        {Kind::Parts, {q1}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::FromParts, {}, {a}, {}, {}, v, {}, {}, {}, {}},
        {Kind::Norm, {q1}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Length, {q1}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Normalize, {q1}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Conjugate, {q1}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Inverse, {q1}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Dot, {q1, q2}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Add, {q1, q2}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Combine, {q1, q2}, {a, b}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Product, {q1, q2}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Rotation, {}, {}, axis, angle, {}, {}, {}, {}, {}},
        {Kind::Angle, {q1, q2}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Exp, {}, {}, axis, angle, {}, {}, {}, {}, {}},
        {Kind::Vector, {}, {}, {}, {}, v, {}, {}, {}, {}},
        {Kind::Rotate, {q1}, {}, {}, {}, v, {}, {}, {}, {}},
        {Kind::Rotate, {}, {}, axis, angle, v, {}, {}, {}, {}},
        {Kind::Matrix, {q1}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Rodrigues, {}, {}, axis, angle, {}, {}, {}, {}, {}},
        {Kind::Units, {}, {}, {}, {}, {}, random.signed_units(8), {}, {}, {}},
        {Kind::Compose, {}, {}, axis, angle, {}, {}, random.axis(), random.angle(), {}},
        {Kind::FromMatrix, {}, {}, {}, {}, {}, {}, {}, {}, rotation_matrix(rotation_quaternion(axis, angle))},
        // q1 with a vector part (a real q1 turns by nothing: refused), normalized and sign-chosen.
        {Kind::AxisAngle, {q1.vector().is_zero() ? q1 + Quaternion{Number(0), Number(1), Number(0), Number(0)} : q1},
         {}, {}, {}, {}, {}, {}, {}, {}},
    };
}

TEST(SolveAnswer, EqualsTheWorkedSolutionsAnswerOnRandomInputs) {
    RandomInputs random(2027);
    for (int round = 0; round < 150; ++round) {
        for (const Problem& p : random_problems(random)) {
            expect_same_answer(p, std::string(kind_info(p.kind).name) + " round " + std::to_string(round));
        }
    }
}

TEST(SolveAnswer, RefusesWhatSolveRefuses) {
    const Quaternion zero{Number(0), Number(0), Number(0), Number(0)};
    const Quaternion one{Number(1), Number(0), Number(0), Number(0)};
    const Vec3 none{Number(0), Number(0), Number(0)};
    const Vec3 x{Number(1), Number(0), Number(0)};
    const Angle right = Angle::from_degrees(Number(90));
    const std::vector<Problem> impossible = {
        {Kind::Normalize, {zero}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Inverse, {zero}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Angle, {one, zero}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Rotate, {zero}, {}, {}, {}, x, {}, {}, {}, {}},
        {Kind::Matrix, {zero}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Rotation, {}, {}, none, right, {}, {}, {}, {}, {}},
        {Kind::Exp, {}, {}, none, right, {}, {}, {}, {}, {}},
        {Kind::Rodrigues, {}, {}, none, right, {}, {}, {}, {}, {}},
        {Kind::Rotate, {}, {}, none, right, x, {}, {}, {}, {}},
        {Kind::Product, {one}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Rotate, {one}, {}, x, right, x, {}, {}, {}, {}},
        {Kind::Rotate, {}, {}, {}, {}, x, {}, {}, {}, {}},
        {Kind::Units, {}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::Units, {}, {}, {}, {}, {}, {Quaternion{Number(2), Number(0), Number(0), Number(0)}}, {}, {}, {}},
        {Kind::Compose, {}, {}, none, right, {}, {}, x, right, {}},
        {Kind::Compose, {}, {}, x, right, {}, {}, {}, {}, {}},
        {Kind::FromMatrix, {}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::AxisAngle, {zero}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::AxisAngle, {one}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::AxisAngle, {Quaternion{Number(-3), Number(0), Number(0), Number(0)}}, {}, {}, {}, {}, {}, {}, {}, {}},
        {Kind::FromMatrix, {}, {}, {}, {}, {}, {}, {}, {}, Matrix3{{{{Number(1), Number(0), Number(0)}, {Number(0), Number(1), Number(0)}, {Number(0), Number(0), Number(-1)}}}}},
    };
    for (const Problem& p : impossible) {
        const std::string kind(kind_info(p.kind).name);
        std::string worked;
        std::string alone;
        try {
            (void)solve(p);
        } catch (const MathError& e) {
            worked = e.what();
        }
        try {
            (void)solve_answer(p);
        } catch (const MathError& e) {
            alone = e.what();
        }
        EXPECT_FALSE(worked.empty()) << kind << ": solve took an impossible problem";
        EXPECT_EQ(alone, worked) << kind << ": solve_answer refuses it as solve does, with the same message";
    }
}

} // namespace
} // namespace qtutor
