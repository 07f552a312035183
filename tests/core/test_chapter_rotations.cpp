// Golden tests: every worked example of chapter 7, solved by qtutor::solve, with
// the chapter's known slips corrected. Expected values are written out here by
// hand (from the chapter and from the formulas), never copied from the program.
// This file: sections 6 to 10 (rotation quaternions, angles, the exponential
// form, rotating vectors, rotation matrices).
#include <array>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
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

// ---- 6) Rotation quaternions ---------------------------------------------------

TEST(Chapter6, Example6_1_AsSolvedWithAxis101) {
    const Solution s = solve(with_axis(Kind::Rotation, vec(1, 0, 1), 90));
    EXPECT_EQ(s.answer.values, (std::vector<Number>{root(2, Rational(1, 2)), frac(1, 2), 0, frac(1, 2)}));
    // v̂ = (1,0,1)/√2 = (1/√2, 0, 1/√2)
    const Step& axis = find_step(s.steps, "rotation.axis_normalize");
    EXPECT_EQ(leaf(item(axis.math, 2)->children[1]), root(2));
    const Number r2 = root(2, Rational(1, 2));
    EXPECT_EQ(leaf_values(last(axis.math)), (std::vector<Number>{r2, 0, r2}));
    EXPECT_EQ(leaf_forms(last(axis.math))[0], NumberForm::RootInDenominator);
    EXPECT_EQ(leaf(last(find_step(axis.substeps, "rotation.axis_length").math)->children[0]), Number(2));
    // θ/2 = 90°/2 = 45°
    const Expr& half = find_step(s.steps, "rotation.half_angle").math;
    ASSERT_EQ(last(half)->kind, ExprKind::Degrees);
    EXPECT_EQ(leaf(last(half)->children[0]), Number(45));
    // sin(θ/2) = cos(θ/2) = √2/2
    EXPECT_EQ(leaf(last(find_step(s.steps, "rotation.half_angle_trig").math)), r2);
    // q = [cos(45°), v̂ sin(45°)] = [√2/2, (√2/2)(1/√2, 0, 1/√2)] = [√2/2, 1/2, 0, 1/2]
    const Expr& q = find_step(s.steps, "rotation.assemble").math;
    const Expr& substituted = item(q, 2);
    EXPECT_EQ(leaf(substituted->children[0]), r2);
    EXPECT_EQ(leaf(substituted->children[1]->children[0]->children[0]), r2);
    EXPECT_EQ(leaf_values(substituted->children[1]->children[1]), (std::vector<Number>{r2, 0, r2}));
    EXPECT_FALSE(has_relation(q, Relation::Approx));
}

TEST(Chapter6, Example6_1_WithTheStatedAxis111) {
    const Solution s = solve(with_axis(Kind::Rotation, vec(1, 1, 1), 90));
    const Number r6 = root(6, Rational(1, 6));
    EXPECT_EQ(s.answer.values, (std::vector<Number>{root(2, Rational(1, 2)), r6, r6, r6}));
    const Number r3 = root(3, Rational(1, 3)); // 1/√3
    const Expr& axis = find_step(s.steps, "rotation.axis_normalize").math;
    EXPECT_EQ(leaf_values(last(axis)), (std::vector<Number>{r3, r3, r3}));
    EXPECT_EQ(leaf_forms(last(axis)), std::vector<NumberForm>(3, NumberForm::RootInDenominator));
}

TEST(Chapter6, Example6_2_AboutTheZAxis) {
    const Solution s = solve(with_axis(Kind::Rotation, vec(0, 0, 1), 60));
    EXPECT_EQ(s.answer.values, (std::vector<Number>{root(3, Rational(1, 2)), 0, 0, frac(1, 2)}));
    // (0,0,1) is already normalized.
    const Step& axis = find_step(s.steps, "rotation.axis_unit");
    EXPECT_EQ(leaf_values(last(axis.math)), values(vec(0, 0, 1)));
    EXPECT_THROW(find_step(s.steps, "rotation.axis_normalize"), std::runtime_error);
    EXPECT_EQ(leaf(last(find_step(s.steps, "rotation.half_angle").math)->children[0]), Number(30));
    // cos(30°) = √3/2, sin(30°) = 1/2
    const Expr& trig = find_step(s.steps, "rotation.half_angle_trig").math;
    ASSERT_EQ(trig->kind, ExprKind::List);
    EXPECT_EQ(leaf(last(trig->children[0])), root(3, Rational(1, 2)));
    EXPECT_EQ(leaf(last(trig->children[1])), frac(1, 2));
}

TEST(Chapter6, Example6_3_HalfTurn) {
    const Solution s = solve(with_axis(Kind::Rotation, vec(1, 2, 2), 180));
    EXPECT_EQ(s.answer.values, (std::vector<Number>{0, frac(1, 3), frac(2, 3), frac(2, 3)}));
    const Step& axis = find_step(s.steps, "rotation.axis_normalize");
    EXPECT_EQ(leaf(item(axis.math, 2)->children[1]), Number(3)); // (1,2,2)/3
    EXPECT_EQ(leaf_values(last(axis.math)), (std::vector<Number>{frac(1, 3), frac(2, 3), frac(2, 3)}));
    EXPECT_EQ(leaf_forms(last(axis.math)), std::vector<NumberForm>(3, NumberForm::Textbook));
    EXPECT_EQ(leaf(last(find_step(axis.substeps, "rotation.axis_length").math)), Number(3)); // √9 = 3
    EXPECT_EQ(leaf(last(find_step(s.steps, "rotation.half_angle").math)->children[0]), Number(90));
    const Expr& trig = find_step(s.steps, "rotation.half_angle_trig").math;
    EXPECT_EQ(leaf(last(trig->children[0])), Number(0)); // cos 90° = 0
    EXPECT_EQ(leaf(last(trig->children[1])), Number(1)); // sin 90° = 1
}

TEST(Chapter6, ApproximateAngleUsesApprox) {
    const Solution s = solve(with_axis(Kind::Rotation, vec(0, 0, 1), 50));
    const double c = std::cos(25.0 / degrees_per_radian);
    const double sn = std::sin(25.0 / degrees_per_radian);
    ASSERT_EQ(s.answer.values.size(), 4u);
    EXPECT_NEAR(s.answer.values[0].to_double(), c, 1e-12);
    EXPECT_FALSE(s.answer.values[0].is_exact());
    EXPECT_NEAR(s.answer.values[3].to_double(), sn, 1e-12);
    EXPECT_EQ(leaf(last(find_step(s.steps, "rotation.half_angle").math)->children[0]), Number(25));
    const Expr& trig = find_step(s.steps, "rotation.half_angle_trig").math;
    ASSERT_EQ(trig->kind, ExprKind::List);
    EXPECT_EQ(trig->children[0]->relations.back(), Relation::Approx); // cos(25°) ≈ 0.9063
    EXPECT_TRUE(has_relation(find_step(s.steps, "rotation.assemble").math, Relation::Approx));
    EXPECT_FALSE(has_relation(find_step(s.steps, "rotation.half_angle").math, Relation::Approx));
    EXPECT_TRUE(has_relation(s.answer.display, Relation::Approx));
}

// ---- 7) Angle between quaternions ---------------------------------------------

TEST(Chapter7, Example7_1_AngleFromOneOverRootSix) {
    const Number r6 = root(6, Rational(1, 6)); // 1/√6
    const Solution s = solve(with_q(Kind::Angle, {quat(Number(2) * r6, r6, 0, -r6), quat(frac(1, 2), frac(1, 2), frac(-1, 2), frac(1, 2))}));
    EXPECT_EQ(s.answer.shape, AnswerShape::Angle);
    ASSERT_EQ(s.answer.values.size(), 1u);
    EXPECT_NEAR(s.answer.values[0].to_double(), std::acos(1.0 / std::sqrt(6.0)) * degrees_per_radian, 1e-9);
    EXPECT_NEAR(s.answer.values[0].to_double(), 65.905, 1e-3);
    // Both inputs are unit quaternions: nothing to normalize.
    EXPECT_TRUE(all_steps(s.steps, "angle.normalize_input").empty());
    const Expr& d = find_step(s.steps, "angle.dot").math;
    EXPECT_EQ(leaf(last(d)), r6);
    EXPECT_EQ(last(d)->form, NumberForm::RootInDenominator);
    // = 1/√6 + 1/(2√6) − 1/(2√6) = 1/√6: the nonzero products listed.
    const Expr& terms = item(d, 3);
    ASSERT_EQ(terms->kind, ExprKind::Sum);
    EXPECT_EQ(numbers_in(terms), (std::vector<Number>{r6, root(6, Rational(1, 12)), root(6, Rational(-1, 12))}));
    // θ = cos⁻¹(q₁ • q₂) = cos⁻¹(1/√6) ≈ 65.91°
    const Expr& a = find_step(s.steps, "angle.acos").math;
    EXPECT_EQ(a->relations.back(), Relation::Approx);
    EXPECT_EQ(leaf(item(a, 2)->children[0]), r6);
    // Notes: q and −q; the turn between the orientations is 2·acos(|q₁ • q₂|).
    ASSERT_EQ(s.notes.size(), 2u);
    EXPECT_EQ(s.notes[0].phrase, "angle.note.same_rotation");
    EXPECT_EQ(s.notes[1].phrase, "angle.note.rotation_between");
    EXPECT_NEAR(leaf(last(s.notes[1].math)->children[0]).to_double(),
                2 * std::acos(1.0 / std::sqrt(6.0)) * degrees_per_radian, 1e-9);
}

TEST(Chapter7, Example7_2_AngleFromRootSixOverFour) {
    const Solution s = solve(with_q(Kind::Angle, {quat(root(2, Rational(1, 2)), frac(1, 2), 0, frac(1, 2)),
                                                  quat(root(3, Rational(1, 2)), 0, frac(1, 2), 0)}));
    EXPECT_EQ(leaf(last(find_step(s.steps, "angle.dot").math)), root(6, Rational(1, 4)));
    EXPECT_NEAR(s.answer.values[0].to_double(), std::acos(std::sqrt(6.0) / 4) * degrees_per_radian, 1e-9);
    EXPECT_NEAR(s.answer.values[0].to_double(), 52.24, 1e-2);
}

TEST(Chapter7, Example7_3_ExactAngle135) {
    const Number r2 = root(2, Rational(1, 2));
    const Solution s = solve(with_q(Kind::Angle, {quat(r2, 0, r2, 0), quat(0, 0, -1, 0)}));
    EXPECT_EQ(leaf(last(find_step(s.steps, "angle.dot").math)), -r2);
    ASSERT_EQ(s.answer.values.size(), 1u);
    EXPECT_TRUE(s.answer.values[0].is_exact());
    EXPECT_EQ(s.answer.values[0], Number(135));
    EXPECT_FALSE(has_relation(find_step(s.steps, "angle.acos").math, Relation::Approx));
    // The turn between the two orientations: 2·cos⁻¹(√2/2) = 90°.
    EXPECT_EQ(leaf(last(s.notes[1].math)->children[0]), Number(90));
}

TEST(Chapter7, NonUnitInputsAreNormalizedFirst) {
    // [2, 0, 0, 0] and [1, 1, 0, 0]: normalized to [1, 0, 0, 0] and [1/√2, 1/√2, 0, 0]; the angle is 45°.
    const Solution s = solve(with_q(Kind::Angle, {quat(2, 0, 0, 0), quat(1, 1, 0, 0)}));
    const auto normalizations = all_steps(s.steps, "angle.normalize_input");
    ASSERT_EQ(normalizations.size(), 2u);
    EXPECT_EQ(leaf(last(find_step(normalizations[0]->substeps, "norm.sum_of_squares").math)), Number(4));
    const Number r2 = root(2, Rational(1, 2));
    EXPECT_EQ(leaf_values(last(find_step(normalizations[1]->substeps, "normalize.divide").math)),
              (std::vector<Number>{r2, r2, 0, 0}));
    EXPECT_EQ(leaf(last(find_step(s.steps, "angle.dot").math)), r2);
    EXPECT_EQ(s.answer.values, (std::vector<Number>{45}));
}

// ---- 8) Exponential form --------------------------------------------------------

TEST(Chapter8, Example8_1_Exponential) {
    const Solution s = solve(with_axis(Kind::Exp, vec(1, 2, 2), 90));
    const Number r2 = root(2, Rational(1, 2));
    EXPECT_EQ(s.answer.shape, AnswerShape::Quaternion);
    EXPECT_EQ(s.answer.values, (std::vector<Number>{r2, root(2, Rational(1, 6)), root(2, Rational(1, 3)), root(2, Rational(1, 3))}));
    EXPECT_EQ(leaf(last(find_step(s.steps, "rotation.half_angle").math)->children[0]), Number(45));
    EXPECT_EQ(leaf_values(last(find_step(s.steps, "rotation.axis_normalize").math)),
              (std::vector<Number>{frac(1, 3), frac(2, 3), frac(2, 3)}));
    // θ = 90° = π/2 and θ/2 = 45° = π/4
    const Expr& rad = find_step(s.steps, "exp.radians").math;
    for (const auto& [index, denominator] : {std::pair<std::size_t, int>{0, 2}, {1, 4}}) {
        const Expr& r = last(rad->children[index]);
        ASSERT_EQ(r->kind, ExprKind::Fraction);
        EXPECT_EQ(r->children[0]->symbol.base, "pi");
        EXPECT_EQ(leaf(r->children[1]), Number(denominator));
    }
    // q = cos(θ/2) + v̂ sin(θ/2) = √2/2 + (√2/2)v̂
    const Expr& cs = last(find_step(s.steps, "exp.cos_sin_form").math);
    ASSERT_EQ(cs->kind, ExprKind::Sum);
    EXPECT_EQ(leaf(cs->children[0]), r2);
    EXPECT_EQ(leaf(cs->children[1]->children[0]->children[0]), r2);
    EXPECT_EQ(cs->children[1]->children[1]->symbol.decoration, Decoration::Hat);
    // q = e^{(θ/2)v̂} = e^{(π/4)v̂}
    const Expr& e = last(find_step(s.steps, "exp.exponential").math);
    ASSERT_EQ(e->kind, ExprKind::Power);
    EXPECT_EQ(e->children[0]->symbol.base, "e");
    const Expr& exponent = e->children[1];
    ASSERT_EQ(exponent->kind, ExprKind::Product);
    EXPECT_EQ(exponent->children[0]->kind, ExprKind::Paren);
    EXPECT_EQ(leaf(exponent->children[0]->children[0]->children[1]), Number(4));
    // The note corrects "e = 2.7".
    ASSERT_EQ(s.notes.size(), 1u);
    EXPECT_NEAR(leaf(last(s.notes[0].math)).to_double(), 2.718281828, 1e-9);
    // The display ends with the quaternion.
    EXPECT_EQ(leaf_values(last(s.answer.display)), s.answer.values);
}

TEST(Chapter8, NonSpecialAngleHasExactRadians) {
    const Solution s = solve(with_axis(Kind::Exp, vec(0, 0, 1), 50));
    // θ = 50° = 5π/18
    const Expr& r = last(find_step(s.steps, "exp.radians").math->children[0]);
    ASSERT_EQ(r->kind, ExprKind::Fraction);
    EXPECT_EQ(leaf(r->children[1]), Number(18));
    EXPECT_EQ(leaf(r->children[0]->children[0]), Number(5));
    EXPECT_NEAR(s.answer.values[0].to_double(), std::cos(25.0 / degrees_per_radian), 1e-12);
    EXPECT_TRUE(has_relation(find_step(s.steps, "rotation.half_angle_trig").math, Relation::Approx));
}

// ---- 9) Vectors and rotating them -------------------------------------------------

TEST(Chapter9, Examples9a_VectorAsQuaternion) {
    Problem p;
    p.kind = Kind::Vector;
    p.vector = vec(1, 3, -5);
    const Solution s = solve(p);
    EXPECT_EQ(s.answer.values, values(quat(0, 1, 3, -5)));
    EXPECT_EQ(leaf_values(last(find_step(s.steps, "vector.pure").math)), values(quat(0, 1, 3, -5)));
    p.vector = vec(0, 0, 1);
    EXPECT_EQ(solve(p).answer.values, values(quat(0, 0, 0, 1)));
}

TEST(Chapter9, Example9b_RotateByAxisAndAngle) {
    // 90° about the x-axis, u⃗ = (0, 1, 2): the chapter gives no answer; u⃗' = (0, −2, 1).
    Problem p = with_axis(Kind::Rotate, vec(1, 0, 0), 90);
    p.vector = vec(0, 1, 2);
    const Solution s = solve(p);
    EXPECT_EQ(s.answer.shape, AnswerShape::Vector);
    EXPECT_EQ(s.answer.values, values(vec(0, -2, 1)));
    const Number r2 = root(2, Rational(1, 2));
    // q = [√2/2, √2/2, 0, 0], with the rotation-quaternion steps nested.
    const Step& q = find_step(s.steps, "rotate.rotation_quaternion");
    EXPECT_EQ(leaf_values(last(q.math)), (std::vector<Number>{r2, r2, 0, 0}));
    EXPECT_NO_THROW(find_step(q.substeps, "rotation.assemble"));
    EXPECT_EQ(leaf_values(last(find_step(s.steps, "rotate.pure").math)), values(quat(0, 0, 1, 2)));
    EXPECT_EQ(leaf_values(last(find_step(s.steps, "conjugate.negate_vector").math)), (std::vector<Number>{r2, -r2, 0, 0}));
    // q[0, u⃗] = [0, 0, −√2/2, 3√2/2], then (q[0, u⃗])q̃ = [0, 0, −2, 1], both with the product steps.
    const Step& first = find_step(s.steps, "rotate.first_product");
    EXPECT_EQ(leaf_values(last(first.math)), (std::vector<Number>{0, 0, -r2, root(2, Rational(3, 2))}));
    EXPECT_NO_THROW(find_step(first.substeps, "product.cross"));
    EXPECT_NO_THROW(find_step(first.substeps, "product.result"));
    const Step& second = find_step(s.steps, "rotate.second_product");
    EXPECT_EQ(leaf_values(last(second.math)), values(quat(0, 0, -2, 1)));
    EXPECT_EQ(leaf_values(last(find_step(second.substeps, "product.result").math)), values(quat(0, 0, -2, 1)));
    const Expr& part = find_step(s.steps, "rotate.vector_part").math;
    EXPECT_EQ(part->relations[1], Relation::Implies);
    EXPECT_EQ(leaf_values(last(part)), values(vec(0, -2, 1)));
}

TEST(Chapter9, Example9b_RotateByTheQuaternion) {
    const Number r2 = root(2, Rational(1, 2));
    Problem p = with_q(Kind::Rotate, {quat(r2, r2, 0, 0)});
    p.vector = vec(0, 1, 2);
    const Solution s = solve(p);
    EXPECT_EQ(s.answer.values, values(vec(0, -2, 1)));
    const Step& given = find_step(s.steps, "rotate.quaternion_given");
    EXPECT_EQ(leaf(last(find_step(given.substeps, "norm.sum_of_squares").math)), Number(1));
}

TEST(Chapter9, RotateNormalizesANonUnitQuaternion) {
    // [1, 1, 0, 0] is the 90° rotation about x once normalized.
    Problem p = with_q(Kind::Rotate, {quat(1, 1, 0, 0)});
    p.vector = vec(0, 1, 2);
    const Solution s = solve(p);
    EXPECT_EQ(s.answer.values, values(vec(0, -2, 1)));
    const Step& n = find_step(s.steps, "rotate.normalize_quaternion");
    EXPECT_EQ(leaf(last(find_step(n.substeps, "norm.sum_of_squares").math)), Number(2));
}

TEST(Chapter9, RotateByApproximateAngle) {
    Problem p = with_axis(Kind::Rotate, vec(0, 0, 1), 50);
    p.vector = vec(1, 0, 0);
    const Solution s = solve(p);
    const double t = 50.0 / degrees_per_radian;
    ASSERT_EQ(s.answer.values.size(), 3u);
    EXPECT_NEAR(s.answer.values[0].to_double(), std::cos(t), 1e-12);
    EXPECT_NEAR(s.answer.values[1].to_double(), std::sin(t), 1e-12);
    EXPECT_NEAR(s.answer.values[2].to_double(), 0.0, 1e-12);
    EXPECT_TRUE(has_relation(s.answer.display, Relation::Approx));
}

// ---- 10) Rotation matrices ------------------------------------------------------

namespace {
Matrix3 rows(std::array<std::array<Number, 3>, 3> r) { return Matrix3{r}; }
std::vector<Number> values(const Matrix3& m) {
    std::vector<Number> out;
    for (const auto& row : m.rows) out.insert(out.end(), row.begin(), row.end());
    return out;
}

// Section 10's matrices of the quaternions of Examples 6.1–6.3, worked out by hand.
struct MatrixCase {
    Vec3 axis;
    int degrees;
    Quaternion q;
    Matrix3 r;
};

std::vector<MatrixCase> matrix_cases() {
    const Number h2 = root(2, Rational(1, 2));  // √2/2
    const Number h3 = root(3, Rational(1, 2));  // √3/2
    const Number s6 = root(6, Rational(1, 6));  // √6/6
    const Number t = frac(1, 3);
    const Number r3 = root(3, Rational(1, 3));  // √3/3
    return {
        {vec(1, 0, 1), 90, quat(h2, frac(1, 2), 0, frac(1, 2)),
         rows({{{frac(1, 2), -h2, frac(1, 2)}, {h2, 0, -h2}, {frac(1, 2), h2, frac(1, 2)}}})},
        {vec(1, 1, 1), 90, quat(h2, s6, s6, s6),
         rows({{{t, t - r3, t + r3}, {t + r3, t, t - r3}, {t - r3, t + r3, t}}})},
        {vec(0, 0, 1), 60, quat(h3, 0, 0, frac(1, 2)),
         rows({{{frac(1, 2), -h3, 0}, {h3, frac(1, 2), 0}, {0, 0, 1}}})},
        {vec(1, 2, 2), 180, quat(0, frac(1, 3), frac(2, 3), frac(2, 3)),
         rows({{{frac(-7, 9), frac(4, 9), frac(4, 9)}, {frac(4, 9), frac(-1, 9), frac(8, 9)},
                {frac(4, 9), frac(8, 9), frac(-1, 9)}}})},
    };
}
} // namespace

TEST(Chapter10, MatricesOfTheRotationQuaternionsOfChapter6) {
    for (const auto& c : matrix_cases()) {
        SCOPED_TRACE(c.degrees);
        const Solution s = solve(with_q(Kind::Matrix, {c.q}));
        EXPECT_EQ(s.answer.shape, AnswerShape::Matrix);
        EXPECT_EQ(s.answer.values, values(c.r));
        EXPECT_TRUE(s.notes.empty()); // unit quaternions: nothing normalized
        const Expr& formula = last(find_step(s.steps, "matrix.formula").math);
        ASSERT_EQ(formula->kind, ExprKind::Matrix);
        EXPECT_EQ(formula->rows, 3);
        for (const auto& n : numbers_in(formula)) EXPECT_TRUE(n == Number(1) || n == Number(2)); // symbols, no values
        const Expr& m = find_step(s.steps, "matrix.substitute").math;
        EXPECT_EQ(item(m, 1)->kind, ExprKind::Matrix);
        EXPECT_EQ(leaf_values(last(m)), values(c.r));
        EXPECT_EQ(numbers_in(find_step(s.steps, "matrix.components").math), values(c.q));
    }
}

TEST(Chapter10, SubstitutedEntryOfExample6_2) {
    const Solution s = solve(with_q(Kind::Matrix, {quat(root(3, Rational(1, 2)), 0, 0, frac(1, 2))}));
    // Entry (0, 1): 2xy − 2wz = 2(0)(0) − 2(√3/2)(1/2).
    const Expr& entry = item(find_step(s.steps, "matrix.substitute").math, 1)->children[1];
    ASSERT_EQ(entry->kind, ExprKind::Sum);
    EXPECT_EQ(numbers_in(entry->children[0]), (std::vector<Number>{2, 0, 0}));
    ASSERT_EQ(entry->children[1]->kind, ExprKind::Negate);
    EXPECT_EQ(numbers_in(entry->children[1]), (std::vector<Number>{2, root(3, Rational(1, 2)), frac(1, 2)}));
}

TEST(Chapter10, RodriguesAgreesWithTheQuaternionMatrix) {
    for (const auto& c : matrix_cases()) {
        SCOPED_TRACE(c.degrees);
        const Solution s = solve(with_axis(Kind::Rodrigues, c.axis, c.degrees));
        EXPECT_EQ(s.answer.values, values(c.r));
        EXPECT_EQ(leaf_values(last(find_step(s.steps, "rodrigues.substitute").math)), values(c.r));
    }
    // Skew of (0, 0, 1) and its square, with sin 60° = √3/2 and 1 − cos 60° = 1/2.
    const Solution s = solve(with_axis(Kind::Rodrigues, vec(0, 0, 1), 60));
    EXPECT_EQ(leaf_values(last(find_step(s.steps, "rodrigues.skew").math)),
              (std::vector<Number>{0, -1, 0, 1, 0, 0, 0, 0, 0}));
    EXPECT_EQ(leaf_values(last(find_step(s.steps, "rodrigues.skew_squared").math)),
              (std::vector<Number>{-1, 0, 0, 0, -1, 0, 0, 0, 0}));
    const Expr& trig = find_step(s.steps, "rodrigues.trig").math;
    EXPECT_EQ(leaf(last(trig->children[0])), root(3, Rational(1, 2)));
    EXPECT_EQ(leaf(last(trig->children[1])), frac(1, 2));
    EXPECT_NO_THROW(find_step(s.steps, "rotation.axis_unit"));
}

TEST(Chapter10, ApproximateAngleMatricesAgree) {
    const Vec3 axis = vec(1, 2, 2);
    const Solution r = solve(with_axis(Kind::Rodrigues, axis, 50));
    const Solution q = solve(with_axis(Kind::Rotation, axis, 50));
    const Solution m = solve(with_q(Kind::Matrix, {quat(q.answer.values[0], q.answer.values[1], q.answer.values[2], q.answer.values[3])}));
    ASSERT_EQ(r.answer.values.size(), 9u);
    ASSERT_EQ(m.answer.values.size(), 9u);
    // Independent check: R·axis = axis for a rotation about the axis.
    const double t = 50.0 / degrees_per_radian;
    const double n[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3};
    for (int i = 0; i < 9; ++i) {
        const int row = i / 3;
        const int col = i % 3;
        const double k[3][3] = {{0, -n[2], n[1]}, {n[2], 0, -n[0]}, {-n[1], n[0], 0}};
        double k2 = 0;
        for (int j = 0; j < 3; ++j) k2 += k[row][j] * k[j][col];
        const double expected = (row == col ? 1.0 : 0.0) + std::sin(t) * k[row][col] + (1 - std::cos(t)) * k2;
        EXPECT_NEAR(r.answer.values[i].to_double(), expected, 1e-12);
        EXPECT_NEAR(m.answer.values[i].to_double(), expected, 1e-9);
    }
    EXPECT_TRUE(has_relation(find_step(r.steps, "rodrigues.trig").math, Relation::Approx));
}

TEST(Chapter10, NonUnitQuaternionIsNormalizedWithANote) {
    // [√3, 0, 0, 1] has N = 4; normalized it is Example 6.2's quaternion.
    const Solution s = solve(with_q(Kind::Matrix, {quat(root(3), 0, 0, 1)}));
    EXPECT_EQ(s.answer.values, values(matrix_cases()[2].r));
    EXPECT_NO_THROW(find_step(s.steps, "matrix.normalize_first"));
    ASSERT_EQ(s.notes.size(), 1u);
    EXPECT_EQ(s.notes[0].phrase, "matrix.note.normalized");
}
