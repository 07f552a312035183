// Golden tests: every worked example of chapter 7, solved by qtutor::solve, with
// the chapter's known slips corrected. Expected values are written out here by
// hand (from the chapter and from the formulas), never copied from the program.
// This file: impossible problems, missing operands, and the phrase keys the
// solutions use.
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/chapter_fixtures.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/math/trig.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/solve/solve.hpp"

using namespace qtutor;
using namespace qtutor::testing;

namespace {

// The keys of content/phrases.json, read with a small scanner (core tests do not link the JSON library).
std::set<std::string> phrase_keys() {
    const auto path = std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "content" / "phrases.json";
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    std::set<std::string> keys;
    std::size_t i = 0;
    while (i < text.size()) {
        if (text[i] != '"') {
            ++i;
            continue;
        }
        std::string token;
        for (++i; i < text.size() && text[i] != '"'; ++i) {
            if (text[i] == '\\') ++i;
            token += text[i];
        }
        ++i;
        std::size_t j = i;
        while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
        if (j < text.size() && text[j] == ':') keys.insert(token);
    }
    return keys;
}

} // namespace

// ---- errors -----------------------------------------------------------------------

TEST(ChapterErrors, ImpossibleProblemsAreMathErrors) {
    EXPECT_THROW(solve(with_q(Kind::Inverse, {quat(0, 0, 0, 0)})), MathError);
    EXPECT_THROW(solve(with_q(Kind::Normalize, {quat(0, 0, 0, 0)})), MathError);
    EXPECT_THROW(solve(with_axis(Kind::Rotation, vec(0, 0, 0), 90)), MathError);
    EXPECT_THROW(solve(with_axis(Kind::Exp, vec(0, 0, 0), 90)), MathError);
    EXPECT_THROW(solve(with_axis(Kind::Rodrigues, vec(0, 0, 0), 90)), MathError);
    EXPECT_THROW(solve(with_q(Kind::Angle, {quat(0, 0, 0, 0), quat(1, 0, 0, 0)})), MathError);
    EXPECT_THROW(solve(with_q(Kind::Matrix, {quat(0, 0, 0, 0)})), MathError);
    Problem rotate_zero = with_q(Kind::Rotate, {quat(0, 0, 0, 0)});
    rotate_zero.vector = vec(1, 0, 0);
    EXPECT_THROW(solve(rotate_zero), MathError);
    EXPECT_THROW(acos_of(Number(2)), MathError);
    EXPECT_THROW(acos_of(Number(Rational(-3, 2))), MathError);
}

TEST(ChapterErrors, MissingOperandsAreMathErrors) {
    EXPECT_THROW(solve(with_q(Kind::Product, {quat(1, 0, 0, 0)})), MathError);
    EXPECT_THROW(solve(with_q(Kind::Norm, {})), MathError);
    Problem combine = with_q(Kind::Combine, {quat(1, 0, 0, 0), quat(1, 0, 0, 0)});
    EXPECT_THROW(solve(combine), MathError);
    Problem from_parts;
    from_parts.kind = Kind::FromParts;
    from_parts.scalars = {1};
    EXPECT_THROW(solve(from_parts), MathError);
    Problem rotation;
    rotation.kind = Kind::Rotation;
    rotation.axis = vec(1, 0, 0);
    EXPECT_THROW(solve(rotation), MathError);
    Problem rotate;
    rotate.kind = Kind::Rotate;
    rotate.vector = vec(1, 0, 0);
    EXPECT_THROW(solve(rotate), MathError);
    rotate.quaternions = {quat(1, 0, 0, 0)};
    rotate.axis = vec(1, 0, 0);
    rotate.angle = Angle::from_degrees(90);
    EXPECT_THROW(solve(rotate), MathError);
}

// ---- the phrase catalogue ----------------------------------------------------------

TEST(ChapterPhrases, EveryPhraseKeyExists) {
    const std::set<std::string> keys = phrase_keys();
    for (const auto& info : all_kinds()) {
        EXPECT_TRUE(keys.contains("kind." + std::string(info.name))) << info.name;
    }
    std::vector<Problem> problems{
        with_q(Kind::Parts, {quat(5, 3, 1, 7)}), with_q(Kind::Norm, {quat(1, 0, 2, -3)}),
        with_q(Kind::Length, {quat(1, 0, 1, -1)}), with_q(Kind::Normalize, {quat(1, 1, 2, -1)}),
        with_q(Kind::Conjugate, {quat(2, 3, -5, 7)}), with_q(Kind::Inverse, {quat(1, 2, 2, 1)}),
        with_q(Kind::Inverse, {quat(1, 0, 0, 0)}), with_q(Kind::Dot, {quat(2, 1, 0, -1), quat(3, 1, -2, 1)}),
        with_q(Kind::Add, {quat(2, 1, 0, -1), quat(3, 1, -2, 1)}), with_q(Kind::Product, {quat(2, 1, 0, 1), quat(3, 1, 2, 1)}),
        with_q(Kind::Angle, {quat(2, 0, 0, 0), quat(1, 1, 0, 0)}), with_q(Kind::Matrix, {quat(1, 0, 0, 1)}),
        with_axis(Kind::Rotation, vec(0, 0, 1), 60), with_axis(Kind::Rotation, vec(1, 2, 2), 50),
        with_axis(Kind::Exp, vec(1, 2, 2), 90), with_axis(Kind::Rodrigues, vec(1, 0, 1), 90),
    };
    Problem combine = with_q(Kind::Combine, {quat(2, 1, 0, -1), quat(3, 1, -2, 1)});
    combine.scalars = {3, -2};
    problems.push_back(combine);
    Problem from_parts;
    from_parts.kind = Kind::FromParts;
    from_parts.scalars = {5};
    from_parts.vector = vec(2, 6, -4);
    problems.push_back(from_parts);
    Problem vector;
    vector.kind = Kind::Vector;
    vector.vector = vec(1, 3, -5);
    problems.push_back(vector);
    for (const Quaternion& q : {quat(1, 0, 0, 0), quat(1, 1, 0, 0)}) {
        Problem rotate = with_q(Kind::Rotate, {q});
        rotate.vector = vec(0, 1, 2);
        problems.push_back(rotate);
    }
    Problem rotate_axis = with_axis(Kind::Rotate, vec(1, 0, 0), 90);
    rotate_axis.vector = vec(0, 1, 2);
    problems.push_back(rotate_axis);
    Problem units;
    units.kind = Kind::Units;
    units.units = {quat(0, 0, -1, 0), quat(0, 1, 0, 0)};
    problems.push_back(units);
    Problem compose = with_axis(Kind::Compose, vec(1, 0, 0), 90);
    compose.axis2 = vec(0, 0, 1);
    compose.angle2 = Angle::from_degrees(Number(90));
    problems.push_back(compose);
    Problem from_matrix;
    from_matrix.kind = Kind::FromMatrix;
    from_matrix.matrix = rotation_matrix(quat(frac(1, 3), frac(-2, 3), frac(2, 3), 0));
    problems.push_back(from_matrix);
    // Normalized and negated, so that every step phrase of axis-angle is used.
    problems.push_back(with_q(Kind::AxisAngle, {quat(-2, 0, 0, 2)}));

    std::set<Kind> kinds;
    for (const auto& p : problems) {
        const Solution s = solve(p);
        kinds.insert(p.kind);
        EXPECT_EQ(s.answer.values.size(), s.answer.forms.size());
        EXPECT_TRUE(static_cast<bool>(s.answer.display));
        EXPECT_TRUE(static_cast<bool>(s.given));
        EXPECT_FALSE(s.steps.empty());
        walk_steps(s.steps, [&](const Step& st) { EXPECT_TRUE(keys.contains(st.phrase)) << st.phrase; });
        walk_steps(s.notes, [&](const Step& st) { EXPECT_TRUE(keys.contains(st.phrase)) << st.phrase; });
    }
    EXPECT_EQ(kinds.size(), all_kinds().size());
}
