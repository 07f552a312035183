// Golden and property tests of kind from-matrix (issue 16): the quaternion of a rotation
// matrix by the trace method (Shepperd's), section 10's matrix read backwards. The
// expected values are worked out here by hand, in the comments, from
//   4w² = 1 + t (t = R₁₁ + R₂₂ + R₃₃), 4x² = 1 + R₁₁ − R₂₂ − R₃₃, 4y² = 1 − R₁₁ + R₂₂ − R₃₃,
//   4z² = 1 − R₁₁ − R₂₂ + R₃₃, 4wx = R₃₂ − R₂₃, 4wy = R₁₃ − R₃₁, 4wz = R₂₁ − R₁₂,
//   4xy = R₁₂ + R₂₁, 4xz = R₁₃ + R₃₁, 4yz = R₂₃ + R₃₂.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/chapter_fixtures.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "support/random_inputs.hpp"

using namespace qtutor;
using namespace qtutor::testing;

namespace {

Solution solve_matrix_text(const std::string& text) { return solve(read_problem(Kind::FromMatrix, {text})); }

std::size_t count_steps(const Solution& s, const std::string& phrase) { return all_steps(s.steps, phrase).size(); }

Problem with_matrix(const Matrix3& m) {
    Problem p;
    p.kind = Kind::FromMatrix;
    p.matrix = m;
    return p;
}

} // namespace

TEST(ChapterFromMatrix, QuarterTurnAboutZ) {
    // R = [[0, −1, 0], [1, 0, 0], [0, 0, 1]]: t = 0 + 0 + 1 = 1; t and R₃₃ tie at 1, t comes
    // first: w = √(1 + 1)/2 = √2/2. x = (R₃₂ − R₂₃)/(4w) = (0 − 0)/(2√2) = 0, y = (R₁₃ − R₃₁)/(4w) = 0,
    // z = (R₂₁ − R₁₂)/(4w) = (1 − (−1))/(2√2) = √2/2: q = [√2/2, 0, 0, √2/2] (90° about z).
    const Solution s = solve_matrix_text("[[0,-1,0],[1,0,0],[0,0,1]]");
    const Number r = root(2, Rational(1, 2));
    EXPECT_EQ(s.answer.values, (std::vector<Number>{r, 0, 0, r}));
    EXPECT_EQ(count_steps(s, "from_matrix.check"), 1U);
    EXPECT_EQ(count_steps(s, "from_matrix.branch_w"), 1U);
    EXPECT_EQ(count_steps(s, "from_matrix.divide"), 1U);
    EXPECT_EQ(count_steps(s, "from_matrix.sign_negated"), 0U);
    // Rows may be written in parentheses, or with ';' between them.
    EXPECT_EQ(solve_matrix_text("[(0,-1,0),(1,0,0),(0,0,1)]").answer.values, s.answer.values);
    EXPECT_EQ(solve_matrix_text("[0,-1,0; 1,0,0; 0,0,1]").answer.values, s.answer.values);
}

TEST(ChapterFromMatrix, HalfTurnAboutXTakesTheXBranchAndSaysWhyTheSignIsKept) {
    // R = diag(1, −1, −1): t = −1, R₁₁ = 1 is the largest: x = √(1 + 1 − (−1) − (−1))/2 = √4/2 = 1;
    // w = (R₃₂ − R₂₃)/(4x) = 0, y = (R₁₂ + R₂₁)/4 = 0, z = (R₁₃ + R₃₁)/4 = 0: q = [0, 1, 0, 0];
    // w = 0 and the first nonzero component, x = 1, is positive already.
    const Solution s = solve_matrix_text("[[1,0,0],[0,-1,0],[0,0,-1]]");
    EXPECT_EQ(s.answer.values, (std::vector<Number>{0, 1, 0, 0}));
    EXPECT_EQ(count_steps(s, "from_matrix.branch_x"), 1U);
    EXPECT_EQ(count_steps(s, "from_matrix.sign_zero_kept"), 1U);
}

TEST(ChapterFromMatrix, NegativeWFromTheXBranchIsNegated) {
    // q = [1/3, −2/3, 2/3, 0] (N = 1/9 + 4/9 + 4/9 = 1) has, by section 10's formula,
    // R = [[1/9, −8/9, 4/9], [−8/9, 1/9, 4/9], [−4/9, −4/9, −7/9]]. t = −5/9; R₁₁ = R₂₂ = 1/9 tie,
    // R₁₁ first: x = √(1 + 1/9 − 1/9 + 7/9)/2 = √(16/9)/2 = 2/3; w = (R₃₂ − R₂₃)/(4x) =
    // (−4/9 − 4/9)/(8/3) = −1/3; y = (R₁₂ + R₂₁)/(4x) = (−16/9)/(8/3) = −2/3; z = (4/9 − 4/9)/(8/3) = 0.
    // So [−1/3, 2/3, −2/3, 0], w < 0: −q = [1/3, −2/3, 2/3, 0].
    const Solution s = solve_matrix_text("[[1/9,-8/9,4/9],[-8/9,1/9,4/9],[-4/9,-4/9,-7/9]]");
    EXPECT_EQ(s.answer.values, (std::vector<Number>{frac(1, 3), frac(-2, 3), frac(2, 3), 0}));
    EXPECT_EQ(count_steps(s, "from_matrix.branch_x"), 1U);
    EXPECT_EQ(count_steps(s, "from_matrix.sign_negated"), 1U);
}

TEST(ChapterFromMatrix, ThirtyDegreesAboutZStaysExactThroughANestedRoot) {
    // R = [[√3/2, −1/2, 0], [1/2, √3/2, 0], [0, 0, 1]] (30° about z): t = 1 + √3, the largest.
    // w = √(2 + √3)/2, and √(2 + √3) = (√6 + √2)/2 (square it: (8 + 2√12)/4 = 2 + √3), so
    // w = (√6 + √2)/4 = cos 15°; z = (1/2 − (−1/2))/(4w) = 1/(√6 + √2) = (√6 − √2)/4 = sin 15°.
    const Solution s = solve_matrix_text("[[sqrt(3)/2,-1/2,0],[1/2,sqrt(3)/2,0],[0,0,1]]");
    const Number w = root(6, Rational(1, 4)) + root(2, Rational(1, 4));
    const Number z = root(6, Rational(1, 4)) - root(2, Rational(1, 4));
    ASSERT_TRUE(s.answer.values[0].is_exact());
    EXPECT_EQ(s.answer.values, (std::vector<Number>{w, 0, 0, z}));
}

TEST(ChapterFromMatrix, AMatrixThatIsNoRotationIsRefused) {
    // det = −1 (a reflection), and rows that are not orthonormal.
    for (const std::string text : {"[[1,0,0],[0,1,0],[0,0,-1]]", "[[1,1,0],[0,1,0],[0,0,1]]", "[[2,0,0],[0,2,0],[0,0,2]]",
                                   "[[0,0,0],[0,0,0],[0,0,0]]", "[[-1,0,0],[0,-1,0],[0,0,-1]]"}) {
        EXPECT_THROW((void)solve_matrix_text(text), MathError) << text;
        EXPECT_THROW((void)solve_answer(read_problem(Kind::FromMatrix, {text})), MathError) << text;
    }
    for (const std::string text : {"", "[[1,0],[0,1]]", "[[1,0,0],[0,1,0]]", "[1,0,0,0,1,0,0,0,1]", "[[1,0,0],[0,1,0],[0,0,1]",
                                   "[[1,0,0],[0,1,0],[0,0,1],[0,0,0]]"}) {
        EXPECT_THROW((void)read_problem(Kind::FromMatrix, {text}), InputError) << text;
    }
}

TEST(ChapterFromMatrix, OfTheMatrixOfQGivesQOrMinusQWithWNotNegative) {
    RandomInputs random(1610);
    int negated = 0;
    int branches[4] = {0, 0, 0, 0};
    for (int n = 0; n < 600; ++n) {
        // Exact rotations: multiples of 30° about integer axes, and normalized integer quaternions.
        Quaternion q = n % 2 == 0 ? rotation_quaternion(random.axis(), random.exact_angle()) : normalized(random.nonzero_quaternion());
        const Matrix3 m = rotation_matrix(q);
        const Solution s = solve(with_matrix(m));
        ++branches[shepperd_branch(m)];
        const Quaternion got = quat(s.answer.values[0], s.answer.values[1], s.answer.values[2], s.answer.values[3]);
        ASSERT_TRUE(got == q || got == -q) << n;
        if (got == -q && !(got == q)) ++negated;
        ASSERT_GE(got.w.sign(), 0) << n;
        if (got.w.is_zero()) {
            const Number first = !got.x.is_zero() ? got.x : !got.y.is_zero() ? got.y : got.z;
            ASSERT_GT(first.sign(), 0) << n;
        }
        for (const Number& c : s.answer.values) ASSERT_TRUE(c.is_exact()) << n;
        // The steps and the plain computation agree.
        ASSERT_EQ(solve_answer(with_matrix(m)).values, s.answer.values) << n;
    }
    EXPECT_GT(negated, 50);
    for (const int b : branches) EXPECT_GT(b, 10);
}
