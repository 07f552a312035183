#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "support/operand_words.hpp"

using namespace qtutor;
using qtutor::testing::operand_words;

namespace {

Exact root(std::int64_t n, Rational c = 1) { return Exact::sqrt_of(n, c); }

// The message of the Error (not an InputError) that read_problem throws, or "" if none.
std::string count_error(Kind kind, const std::vector<std::string>& operands) {
    try {
        read_problem(kind, operands);
    } catch (const InputError& e) {
        return std::string("InputError: ") + e.what();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

const Quaternion q1{2, 1, 0, -1};
const Quaternion q2{3, 1, -2, 1};

} // namespace

TEST(ProblemReader, SingleQuaternionKinds) {
    for (const Kind kind : {Kind::Parts, Kind::Norm, Kind::Length, Kind::Normalize, Kind::Conjugate, Kind::Inverse,
                            Kind::Matrix}) {
        SCOPED_TRACE(std::string(kind_info(kind).name));
        const Problem p = read_problem(kind, {"[5, 3, 1, 7]"});
        EXPECT_EQ(p.kind, kind);
        ASSERT_EQ(p.quaternions.size(), 1U);
        EXPECT_EQ(p.quaternions[0], (Quaternion{5, 3, 1, 7}));
        EXPECT_TRUE(p.scalars.empty());
        EXPECT_FALSE(p.axis || p.angle || p.vector);
    }
}

TEST(ProblemReader, TwoQuaternionKindsKeepTheOrder) {
    for (const Kind kind : {Kind::Dot, Kind::Add, Kind::Product, Kind::Angle}) {
        SCOPED_TRACE(std::string(kind_info(kind).name));
        const Problem p = read_problem(kind, {"[2,1,0,-1]", "3 + i - 2j + k"});
        EXPECT_EQ(p.kind, kind);
        ASSERT_EQ(p.quaternions.size(), 2U);
        EXPECT_EQ(p.quaternions[0], q1);
        EXPECT_EQ(p.quaternions[1], q2);
        EXPECT_TRUE(p.scalars.empty());
        EXPECT_FALSE(p.axis || p.angle || p.vector);
    }
}

TEST(ProblemReader, Combine) {
    const Problem p = read_problem(Kind::Combine, operand_words("3 [2,1,0,-1] -2 [3,1,-2,1]"));
    EXPECT_EQ(p.kind, Kind::Combine);
    ASSERT_EQ(p.scalars.size(), 2U);
    EXPECT_EQ(p.scalars[0], Number(3));
    EXPECT_EQ(p.scalars[1], Number(-2));
    ASSERT_EQ(p.quaternions.size(), 2U);
    EXPECT_EQ(p.quaternions[0], q1);
    EXPECT_EQ(p.quaternions[1], q2);

    const Problem roots = read_problem(Kind::Combine, {"sqrt(2)/2", "i", "-1/3", "[1, (0, 0, 1)]"});
    EXPECT_EQ(roots.scalars[0], Number(root(2, Rational(1, 2))));
    EXPECT_EQ(roots.scalars[1], Number(Rational(-1, 3)));
    EXPECT_EQ(roots.quaternions[0], (Quaternion{0, 1, 0, 0}));
    EXPECT_EQ(roots.quaternions[1], (Quaternion{1, 0, 0, 1}));
}

TEST(ProblemReader, FromPartsAndVector) {
    const Problem parts = read_problem(Kind::FromParts, {"5", "(2,6,-4)"});
    ASSERT_EQ(parts.scalars.size(), 1U);
    EXPECT_EQ(parts.scalars[0], Number(5));
    ASSERT_TRUE(parts.vector);
    EXPECT_EQ(*parts.vector, (Vec3{2, 6, -4}));
    EXPECT_TRUE(parts.quaternions.empty());
    EXPECT_FALSE(parts.axis || parts.angle);

    const Problem vector = read_problem(Kind::Vector, {"<1, 3, -5>"});
    ASSERT_TRUE(vector.vector);
    EXPECT_EQ(*vector.vector, (Vec3{1, 3, -5}));
    EXPECT_TRUE(vector.quaternions.empty() && vector.scalars.empty());
    EXPECT_FALSE(vector.axis || vector.angle);
}

TEST(ProblemReader, AxisAngleKinds) {
    for (const Kind kind : {Kind::Rotation, Kind::Exp, Kind::Rodrigues}) {
        SCOPED_TRACE(std::string(kind_info(kind).name));
        const Problem p = read_problem(kind, {"(1,2,2)", "pi/2"});
        EXPECT_EQ(p.kind, kind);
        ASSERT_TRUE(p.axis);
        EXPECT_EQ(*p.axis, (Vec3{1, 2, 2}));
        ASSERT_TRUE(p.angle);
        EXPECT_EQ(p.angle->degrees, Number(90));
        EXPECT_TRUE(p.angle->degrees.is_exact());
        EXPECT_FALSE(p.vector);
        EXPECT_TRUE(p.quaternions.empty() && p.scalars.empty());
    }
}

TEST(ProblemReader, RotateWithAQuaternion) {
    const Problem p = read_problem(Kind::Rotate, {"[sqrt(2)/2, sqrt(2)/2, 0, 0]", "<0, 1, 2>"});
    ASSERT_EQ(p.quaternions.size(), 1U);
    EXPECT_EQ(p.quaternions[0], (Quaternion{root(2, Rational(1, 2)), root(2, Rational(1, 2)), 0, 0}));
    ASSERT_TRUE(p.vector);
    EXPECT_EQ(*p.vector, (Vec3{0, 1, 2}));
    EXPECT_FALSE(p.axis || p.angle);
}

TEST(ProblemReader, RotateWithAxisAndAngle) {
    const Problem p = read_problem(Kind::Rotate, operand_words("(1,0,0) 90 (0,1,2)"));
    EXPECT_TRUE(p.quaternions.empty());
    ASSERT_TRUE(p.axis && p.angle && p.vector);
    EXPECT_EQ(*p.axis, (Vec3{1, 0, 0}));
    EXPECT_EQ(p.angle->degrees, Number(90));
    EXPECT_EQ(*p.vector, (Vec3{0, 1, 2}));
}

TEST(ProblemReader, EveryKindReadsItsOwnExample) {
    for (const auto& info : all_kinds()) {
        SCOPED_TRACE(std::string(info.name));
        const Problem p = read_problem(info.kind, operand_words(info.example));
        EXPECT_EQ(p.kind, info.kind);
    }
}

TEST(ProblemReader, ImpossibleValuesAreLeftToTheSolvers) {
    const Problem p = read_problem(Kind::Rotation, {"(0,0,0)", "90"});
    EXPECT_TRUE(p.axis->is_zero());
    EXPECT_TRUE(read_problem(Kind::Inverse, {"[0,0,0,0]"}).quaternions[0].is_zero());
}

TEST(ProblemReader, WrongOperandCounts) {
    EXPECT_EQ(count_error(Kind::Product, {"[2,1,0,1]"}), "product takes 2 operands (Q1 Q2), got 1");
    EXPECT_EQ(count_error(Kind::Norm, {}), "norm takes 1 operand (Q), got 0");
    EXPECT_EQ(count_error(Kind::Norm, {"[1,0,0,0]", "[1,0,0,0]"}), "norm takes 1 operand (Q), got 2");
    EXPECT_EQ(count_error(Kind::Combine, operand_words("3 [2,1,0,-1] -2")), "combine takes 4 operands (A Q1 B Q2), got 3");
    EXPECT_EQ(count_error(Kind::FromParts, {"5"}), "from-parts takes 2 operands (REAL VECTOR), got 1");
    EXPECT_EQ(count_error(Kind::Rotation, {"(1,0,0)"}), "rotation takes 2 operands (AXIS ANGLE), got 1");
    EXPECT_EQ(count_error(Kind::Rotate, {"(1,0,0)"}),
              "rotate takes 2 operands (Q VECTOR) or 3 operands (AXIS ANGLE VECTOR), got 1");
    EXPECT_EQ(count_error(Kind::Rotate, operand_words("a b c d")),
              "rotate takes 2 operands (Q VECTOR) or 3 operands (AXIS ANGLE VECTOR), got 4");
}

TEST(ProblemReader, MalformedOperandsNameTheOperand) {
    try {
        read_problem(Kind::Product, {"[2,1,0,1]", "[3,1 2,1]"});
        FAIL() << "did not throw";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "operand 2 (Q2): expected ',' or ']' after a component");
        EXPECT_EQ(e.input(), "[3,1 2,1]");
        EXPECT_EQ(e.position(), 5U);
    }
    try {
        read_problem(Kind::Combine, {"x", "[1,0,0,0]", "2", "[1,0,0,0]"});
        FAIL() << "did not throw";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "operand 1 (A): expected a number, found 'x'");
        EXPECT_EQ(e.input(), "x");
        EXPECT_EQ(e.position(), 0U);
    }
    try {
        read_problem(Kind::Rotate, {"(1,0,0)", "pi/2 deg", "(0,1,2)"});
        FAIL() << "did not throw";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "operand 2 (ANGLE): an angle written with \u03C0 is in radians, not degrees");
        EXPECT_EQ(e.position(), 5U);
    }
    try {
        read_problem(Kind::Rotate, {"[1,0,0,0]", "(0,1)"});
        FAIL() << "did not throw";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "operand 2 (VECTOR): a vector has 3 components, found 2");
        EXPECT_EQ(e.input(), "(0,1)");
        EXPECT_EQ(e.position(), 4U);
    }
    try {
        read_problem(Kind::FromParts, {std::string(10'001, '9'), "(1,2,3)"});
        FAIL() << "did not throw";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "operand 1 (REAL): number too large: more than 10000 digits");
    }
    try {
        read_problem(Kind::Rodrigues, {"(1,2,3", "60"});
        FAIL() << "did not throw";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "operand 1 (AXIS): expected ')' to close the vector");
        EXPECT_EQ(e.position(), 6U);
    }
}
