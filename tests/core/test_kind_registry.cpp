// The two per-kind tables: the traits (model/kind.cpp) and the behaviour
// (kinds/kind_registry.cpp). One complete row per kind, in Kind order, and traits
// that say what the solvers do.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/kinds/kind_registry.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "support/operand_words.hpp"

namespace qtutor {
namespace {

using testing::operand_words;

// The MathError message of solve(p), or "" when it solves.
std::string refusal(const Problem& p) {
    try {
        (void)solve(p);
    } catch (const MathError& e) {
        return e.what();
    }
    return "";
}

TEST(KindRegistry, EveryKindHasOneCompleteRowInKindOrder) {
    ASSERT_EQ(all_kinds().size(), kind_count);
    ASSERT_EQ(all_kind_behaviours().size(), kind_count);
    for (std::size_t i = 0; i < kind_count; ++i) {
        const Kind kind = static_cast<Kind>(i);
        SCOPED_TRACE(std::string(kind_info(kind).name));
        EXPECT_EQ(all_kinds()[i].kind, kind);
        EXPECT_EQ(kind_info(kind).kind, kind);
        const KindBehaviour& row = kind_behaviour(kind);
        EXPECT_EQ(row.kind, kind);
        EXPECT_NE(row.solution, nullptr);
        EXPECT_NE(row.answer, nullptr);
        EXPECT_NE(row.mistakes, nullptr);
        EXPECT_NE(row.candidate, nullptr);
    }
    EXPECT_THROW((void)kind_info(static_cast<Kind>(kind_count)), std::logic_error);
    EXPECT_THROW((void)kind_behaviour(static_cast<Kind>(kind_count)), std::logic_error);
}

TEST(KindRegistry, EveryUsageNameIsAnOperand) {
    for (const KindInfo& info : all_kinds()) {
        for (const auto& form : operand_forms(info)) {
            for (const auto name : form) EXPECT_NO_THROW((void)operand_named(name)) << info.name << " " << name;
        }
    }
    EXPECT_THROW((void)operand_named("W"), std::logic_error);
}

TEST(KindRegistry, TraitsSayWhatTheSolversDo) {
    for (const KindInfo& info : all_kinds()) {
        SCOPED_TRACE(std::string(info.name));
        const Problem example = read_problem(info.kind, operand_words(info.example));
        const Solution solved = solve(example);
        EXPECT_EQ(solved.answer.shape, info.answer);
        EXPECT_EQ(solve_answer(example).shape, info.answer);
        EXPECT_EQ(default_check_policy(info.kind).accept_negated, info.negated == NegatedAnswer::SameRotation);
        if (example.quaternions.empty()) continue;
        // The zero quaternion: refused with the kind's message, or taken.
        Problem zero = example;
        zero.quaternions[0] = Quaternion{Number(0), Number(0), Number(0), Number(0)};
        const std::string operand = info.kind == Kind::Angle ? "1" : "";
        EXPECT_EQ(refusal(zero), info.zero_quaternion.empty() ? "" : std::string(info.zero_quaternion) + operand);
    }
}

TEST(KindRegistry, MissingOperandsAreNamed) {
    const Quaternion q{Number(1), Number(0), Number(0), Number(0)};
    const Vec3 v{Number(1), Number(0), Number(0)};
    const Angle right = Angle::from_degrees(Number(90));
    const auto only = [](Kind kind) {
        Problem p;
        p.kind = kind;
        return p;
    };
    for (const Kind kind : {Kind::Parts, Kind::Norm, Kind::Length, Kind::Normalize, Kind::Conjugate, Kind::Inverse,
                            Kind::Matrix}) {
        EXPECT_EQ(refusal(only(kind)), std::string(kind_info(kind).name) + " needs 1 quaternion, got 0");
    }
    for (const Kind kind : {Kind::Dot, Kind::Add, Kind::Product, Kind::Angle}) {
        Problem p = only(kind);
        p.quaternions = {q};
        EXPECT_EQ(refusal(p), std::string(kind_info(kind).name) + " needs 2 quaternions, got 1");
    }
    for (const Kind kind : {Kind::Rotation, Kind::Exp, Kind::Rodrigues}) {
        const std::string name(kind_info(kind).name);
        Problem p = only(kind);
        EXPECT_EQ(refusal(p), name + " needs a rotation axis");
        p.axis = v;
        EXPECT_EQ(refusal(p), name + " needs an angle");
    }
    Problem from_parts = only(Kind::FromParts);
    EXPECT_EQ(refusal(from_parts), "from-parts needs 1 number, got 0");
    from_parts.scalars = {Number(2)};
    EXPECT_EQ(refusal(from_parts), "from-parts needs a vector");

    Problem combine = only(Kind::Combine);
    combine.quaternions = {q, q};
    combine.scalars = {Number(2)};
    EXPECT_EQ(refusal(combine), "combine needs 2 numbers, got 1");
    combine.scalars = {Number(2), Number(3)};
    combine.quaternions = {};
    EXPECT_EQ(refusal(combine), "combine needs 2 quaternions, got 0");

    EXPECT_EQ(refusal(only(Kind::Vector)), "vector needs a vector");

    Problem rotate = only(Kind::Rotate);
    EXPECT_EQ(refusal(rotate), "rotate needs a vector");
    rotate.vector = v;
    EXPECT_EQ(refusal(rotate), "rotate needs a quaternion, or an axis and an angle");
    rotate.angle = right;
    EXPECT_EQ(refusal(rotate), "rotate needs a rotation axis");
    rotate.quaternions = {q};
    EXPECT_EQ(refusal(rotate), "rotate takes either a quaternion or an axis and an angle, not both");
    rotate.angle.reset();
    rotate.quaternions = {q, q};
    EXPECT_EQ(refusal(rotate), "rotate needs 1 quaternion, got 2");
    rotate.quaternions = {};
    rotate.axis = v;
    EXPECT_EQ(refusal(rotate), "rotate needs an angle");
}

} // namespace
} // namespace qtutor
