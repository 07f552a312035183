// Golden tests: every worked example of chapter 7, solved by qtutor::solve, with
// the chapter's known slips corrected. Expected values are written out here by
// hand (from the chapter and from the formulas), never copied from the program.
// This file: sections 1 to 5 (parts, norm and length, conjugate, inverse, algebra).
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

// ---- 1) Definition ---------------------------------------------------------

TEST(Chapter1, Example1_1_RealPartAndVectorPart) {
    const Solution s = solve(with_q(Kind::Parts, {quat(5, 3, 1, 7)}));
    EXPECT_EQ(s.answer.shape, AnswerShape::Parts);
    EXPECT_EQ(s.answer.values, (std::vector<Number>{5, 3, 1, 7}));
    EXPECT_EQ(s.answer.forms.size(), 4u);
    EXPECT_EQ(leaf(last(find_step(s.steps, "parts.real").math)), Number(5));
    EXPECT_EQ(leaf_values(last(find_step(s.steps, "parts.vector").math)), (std::vector<Number>{3, 1, 7}));
    EXPECT_EQ(s.given->kind, ExprKind::List);
}

TEST(Chapter1, Example1_2_QuaternionFromParts) {
    Problem p;
    p.kind = Kind::FromParts;
    p.scalars = {5};
    p.vector = vec(2, 6, -4);
    const Solution s = solve(p);
    EXPECT_EQ(s.answer.shape, AnswerShape::Quaternion);
    EXPECT_EQ(s.answer.values, values(quat(5, 2, 6, -4)));
    EXPECT_EQ(leaf_values(last(find_step(s.steps, "from_parts.bracket").math)), values(quat(5, 2, 6, -4)));
    // q = 5 + 2i⃗ + 6j⃗ − 4k⃗: the last term is a subtraction of 4k⃗.
    const Expr& ijk = last(find_step(s.steps, "from_parts.ijk").math);
    ASSERT_EQ(ijk->kind, ExprKind::Sum);
    ASSERT_EQ(ijk->children.size(), 4u);
    EXPECT_EQ(leaf(ijk->children[0]), Number(5));
    const Expr& minus_4k = ijk->children[3];
    ASSERT_EQ(minus_4k->kind, ExprKind::Negate);
    ASSERT_EQ(minus_4k->children[0]->kind, ExprKind::Product);
    EXPECT_EQ(leaf(minus_4k->children[0]->children[0]), Number(4));
    EXPECT_EQ(minus_4k->children[0]->children[1]->symbol.base, "k");
    EXPECT_EQ(minus_4k->children[0]->children[1]->symbol.decoration, Decoration::Vec);
    // q = 5 + v⃗ = [5, v⃗].
    const Expr& bracket = last(find_step(s.steps, "from_parts.vector_form").math);
    ASSERT_EQ(bracket->kind, ExprKind::Tuple);
    EXPECT_EQ(leaf(bracket->children[0]), Number(5));
    EXPECT_EQ(bracket->children[1]->symbol.decoration, Decoration::Vec);
}

TEST(Chapter1, Example1_3_CoefficientOneIsNotWritten) {
    Problem p;
    p.kind = Kind::FromParts;
    p.scalars = {10};
    p.vector = vec(1, 2, 3);
    const Solution s = solve(p);
    EXPECT_EQ(s.answer.values, values(quat(10, 1, 2, 3)));
    const Expr& ijk = last(find_step(s.steps, "from_parts.ijk").math);
    ASSERT_EQ(ijk->kind, ExprKind::Sum);
    ASSERT_EQ(ijk->children.size(), 4u);
    EXPECT_EQ(ijk->children[1]->kind, ExprKind::Symbol); // i⃗, not 1i⃗
    EXPECT_EQ(ijk->children[1]->symbol.base, "i");
}

// ---- 2) Norm, length, normalizing ------------------------------------------

TEST(Chapter2, Example2_1_Norm) {
    const Solution s = solve(with_q(Kind::Norm, {quat(1, 0, 2, -3)}));
    EXPECT_EQ(s.answer.shape, AnswerShape::Scalar);
    EXPECT_EQ(s.answer.values, (std::vector<Number>{14}));
    const Expr& m = find_step(s.steps, "norm.sum_of_squares").math;
    // N(q) = 1² + 0² + 2² + (−3)² = 1 + 0 + 4 + 9 = 14
    const Expr& squares = item(m, 1);
    ASSERT_EQ(squares->kind, ExprKind::Sum);
    ASSERT_EQ(squares->children.size(), 4u);
    const Expr& minus3 = squares->children[3];
    ASSERT_EQ(minus3->kind, ExprKind::Power);
    EXPECT_EQ(minus3->children[0]->kind, ExprKind::Paren);
    EXPECT_EQ(leaf(minus3->children[0]->children[0]), Number(-3));
    EXPECT_EQ(numbers_in(item(m, 2)), (std::vector<Number>{1, 0, 4, 9}));
    EXPECT_EQ(leaf(last(m)), Number(14));
}

TEST(Chapter2, Example2_2_LengthIsRootThree) {
    const Solution s = solve(with_q(Kind::Length, {quat(1, 0, 1, -1)}));
    EXPECT_EQ(s.answer.values, (std::vector<Number>{root(3)}));
    EXPECT_EQ(leaf(last(find_step(s.steps, "norm.sum_of_squares").math)), Number(3));
    // L(q) = √N(q) = √3, not followed by a second √3.
    const Expr& l = find_step(s.steps, "length.root").math;
    EXPECT_EQ(last(l)->kind, ExprKind::Sqrt);
    EXPECT_EQ(leaf(last(l)->children[0]), Number(3));
}

TEST(Chapter2, Example2_3_LengthIsThree) {
    const Solution s = solve(with_q(Kind::Length, {quat(1, 0, 2, 2)}));
    EXPECT_EQ(s.answer.values, (std::vector<Number>{3}));
    EXPECT_EQ(numbers_in(item(find_step(s.steps, "norm.sum_of_squares").math, 2)), (std::vector<Number>{1, 0, 4, 4}));
    const Expr& l = find_step(s.steps, "length.root").math;
    EXPECT_EQ(leaf(last(l)), Number(3));        // √9 = 3
    EXPECT_EQ(leaf(item(l, 2)->children[0]), Number(9));
}

TEST(Chapter2, Example2_4_NormalizeByRationalLength) {
    const Solution s = solve(with_q(Kind::Normalize, {quat(2, 0, 2, -1)}));
    const std::vector<Number> expected{frac(2, 3), 0, frac(2, 3), frac(-1, 3)};
    EXPECT_EQ(s.answer.values, expected);
    EXPECT_EQ(s.answer.forms, std::vector<NumberForm>(4, NumberForm::Textbook));
    EXPECT_EQ(leaf(last(find_step(s.steps, "norm.sum_of_squares").math)), Number(9));
    EXPECT_EQ(leaf(last(find_step(s.steps, "length.root").math)), Number(3));
    const Expr& d = find_step(s.steps, "normalize.divide").math;
    // q_n = q/√N(q) = q/L(q) = q/3 = [2/3, 0, 2/3, −1/3]
    const Expr& by3 = item(d, 3);
    ASSERT_EQ(by3->kind, ExprKind::Fraction);
    EXPECT_EQ(leaf(by3->children[1]), Number(3));
    EXPECT_EQ(leaf_values(last(d)), expected);
}

TEST(Chapter2, Example2_5_NormalizeKeepsRootInDenominator) {
    const Solution s = solve(with_q(Kind::Normalize, {quat(1, 1, 2, -1)}));
    const Number r7 = root(7, Rational(1, 7)); // 1/√7
    const std::vector<Number> expected{r7, r7, Number(2) * r7, -r7};
    EXPECT_EQ(s.answer.values, expected);
    EXPECT_EQ(s.answer.forms, std::vector<NumberForm>(4, NumberForm::RootInDenominator));
    EXPECT_EQ(leaf(last(find_step(s.steps, "norm.sum_of_squares").math)), Number(7));
    const Expr& d = find_step(s.steps, "normalize.divide").math;
    EXPECT_EQ(leaf(item(d, 3)->children[1]), root(7)); // q/√7
    EXPECT_EQ(leaf_values(last(d)), expected);
    EXPECT_EQ(leaf_forms(last(d)), std::vector<NumberForm>(4, NumberForm::RootInDenominator));
}

// ---- 3) Conjugate ------------------------------------------------------------

TEST(Chapter3, Examples3_1To3_3_Conjugates) {
    EXPECT_EQ(solve(with_q(Kind::Conjugate, {quat(2, 3, -5, 7)})).answer.values, values(quat(2, -3, 5, -7)));
    EXPECT_EQ(solve(with_q(Kind::Conjugate, {quat(-2, 5, 9, -1)})).answer.values, values(quat(-2, -5, -9, 1)));
    const Solution s = solve(with_q(Kind::Conjugate, {quat(-3, -10, 6, -4)}));
    EXPECT_EQ(s.answer.values, values(quat(-3, 10, -6, 4)));
    EXPECT_EQ(leaf_values(last(find_step(s.steps, "conjugate.negate_vector").math)), values(quat(-3, 10, -6, 4)));
    EXPECT_EQ(s.answer.display->children[0]->symbol.decoration, Decoration::Tilde);
}

// ---- 4) Inverse --------------------------------------------------------------

TEST(Chapter4, Example4_1_Inverse) {
    const Solution s = solve(with_q(Kind::Inverse, {quat(1, 0, -1, 1)}));
    EXPECT_EQ(s.answer.values, (std::vector<Number>{frac(1, 3), 0, frac(1, 3), frac(-1, 3)}));
    EXPECT_EQ(leaf(last(find_step(s.steps, "norm.sum_of_squares").math)), Number(3));
    EXPECT_EQ(leaf_values(last(find_step(s.steps, "conjugate.negate_vector").math)), values(quat(1, 0, 1, -1)));
    // Nothing to reduce: q⁻¹ = q̃/N(q) = q̃/3 = [1/3, 0, 1/3, −1/3].
    const Expr& d = find_step(s.steps, "inverse.divide").math;
    EXPECT_EQ(d->children.size(), 4u);
    EXPECT_EQ(leaf(item(d, 2)->children[1]), Number(3));
}

TEST(Chapter4, Example4_2_InverseShowsUnreducedFractions) {
    const Solution s = solve(with_q(Kind::Inverse, {quat(1, 2, 2, 1)}));
    const std::vector<Number> expected{frac(1, 10), frac(-1, 5), frac(-1, 5), frac(-1, 10)};
    EXPECT_EQ(s.answer.values, expected);
    EXPECT_EQ(leaf(last(find_step(s.steps, "norm.sum_of_squares").math)), Number(10));
    EXPECT_EQ(leaf_values(last(find_step(s.steps, "conjugate.negate_vector").math)), values(quat(1, -2, -2, -1)));
    const Expr& d = find_step(s.steps, "inverse.divide").math;
    ASSERT_EQ(d->children.size(), 5u);
    EXPECT_EQ(leaf(item(d, 2)->children[1]), Number(10)); // q̃/10
    // [1/10, −2/10, −2/10, −1/10] as fractions of integer leaves.
    const Expr& unreduced = item(d, 3);
    ASSERT_EQ(unreduced->kind, ExprKind::Tuple);
    std::vector<std::pair<Number, Number>> fractions;
    for (const auto& c : unreduced->children) {
        ASSERT_EQ(c->kind, ExprKind::Fraction);
        fractions.emplace_back(leaf(c->children[0]), leaf(c->children[1]));
    }
    const std::vector<std::pair<Number, Number>> expected_fractions{{1, 10}, {-2, 10}, {-2, 10}, {-1, 10}};
    EXPECT_EQ(fractions, expected_fractions);
    EXPECT_EQ(leaf_values(last(d)), expected);
}

TEST(Chapter4, InverseOfUnitQuaternionNotesConjugate) {
    const Solution s = solve(with_q(Kind::Inverse, {quat(0, 0, -1, 0)}));
    EXPECT_EQ(s.answer.values, values(quat(0, 0, 1, 0)));
    ASSERT_EQ(s.notes.size(), 1u);
    EXPECT_EQ(s.notes[0].phrase, "inverse.note.unit");
}

// ---- 5) Algebra --------------------------------------------------------------

namespace {
// Pairs (a)(b) of the products in a dot-product chain's third item.
std::vector<std::pair<Number, Number>> factor_pairs(const Expr& products) {
    std::vector<std::pair<Number, Number>> out;
    if (products->kind != ExprKind::Sum) throw std::runtime_error("not a sum");
    for (const auto& p : products->children) {
        if (p->kind != ExprKind::Product || p->product_style != ProductStyle::Implicit || p->children.size() != 2 ||
            p->children[0]->kind != ExprKind::Paren || p->children[1]->kind != ExprKind::Paren) {
            throw std::runtime_error("not a product of parenthesized factors");
        }
        out.emplace_back(leaf(p->children[0]->children[0]), leaf(p->children[1]->children[0]));
    }
    return out;
}
} // namespace

TEST(Chapter5, Example5_a_1_DotProducts) {
    const Quaternion q1 = quat(2, 1, 0, -1);
    const Quaternion q2 = quat(3, 1, -2, 1);
    const Quaternion q3 = quat(2, 0, -3, 1);
    const Solution s12 = solve(with_q(Kind::Dot, {q1, q2}));
    EXPECT_EQ(s12.answer.values, (std::vector<Number>{6}));
    const Expr& m = find_step(s12.steps, "dot.products").math;
    const std::vector<std::pair<Number, Number>> pairs{{2, 3}, {1, 1}, {0, -2}, {-1, 1}};
    EXPECT_EQ(factor_pairs(item(m, 2)), pairs);
    EXPECT_EQ(item(m, 1)->product_style, ProductStyle::Bullet);
    EXPECT_EQ(leaf(last(m)), Number(6));

    // The chapter's slip: q₃ • q₂ = (2)(3) + (0)(1) + (−3)(−2) + (1)(1) = 13, not 1.
    const Solution s32 = solve(with_q(Kind::Dot, {q3, q2}));
    EXPECT_EQ(s32.answer.values, (std::vector<Number>{13}));
    const Expr& m32 = find_step(s32.steps, "dot.products").math;
    const std::vector<std::pair<Number, Number>> pairs32{{2, 3}, {0, 1}, {-3, -2}, {1, 1}};
    EXPECT_EQ(factor_pairs(item(m32, 2)), pairs32);
    EXPECT_EQ(leaf(last(m32)), Number(13));
}

TEST(Chapter5, Example5_b_1_Sum) {
    const Solution s = solve(with_q(Kind::Add, {quat(2, 1, 0, -1), quat(3, 1, -2, 1)}));
    EXPECT_EQ(s.answer.values, values(quat(5, 2, -2, 0)));
    const Expr& m = find_step(s.steps, "add.componentwise").math;
    EXPECT_EQ(leaf_values(last(m)), values(quat(5, 2, -2, 0)));
    // [2 + 3, 1 + 1, 0 + (−2), −1 + 1]
    EXPECT_EQ(numbers_in(item(m, 2)), (std::vector<Number>{2, 3, 1, 1, 0, -2, -1, 1}));
}

TEST(Chapter5, Example5_b_2_LinearCombinationWithSubtraction) {
    // The chapter titles it "q₁ + q₂" but computes 3q₁ − 2q₂.
    Problem p = with_q(Kind::Combine, {quat(2, 1, 0, -1), quat(3, 1, -2, 1)});
    p.scalars = {3, -2};
    const Solution s = solve(p);
    EXPECT_EQ(s.answer.values, values(quat(0, 1, 4, -5)));
    const Expr& m = find_step(s.steps, "combine.scale_and_add").math;
    // 3q₁ − 2q₂: the second term is a subtraction of 2q₂.
    const Expr& lhs = item(m, 0);
    ASSERT_EQ(lhs->kind, ExprKind::Sum);
    ASSERT_EQ(lhs->children[1]->kind, ExprKind::Negate);
    EXPECT_EQ(leaf(lhs->children[1]->children[0]->children[0]), Number(2));
    // [6,3,0,−3] − [6,2,−4,2]
    const Expr& scaled = item(m, 2);
    ASSERT_EQ(scaled->kind, ExprKind::Sum);
    EXPECT_EQ(leaf_values(scaled->children[0]), values(quat(6, 3, 0, -3)));
    ASSERT_EQ(scaled->children[1]->kind, ExprKind::Negate);
    EXPECT_EQ(leaf_values(scaled->children[1]->children[0]), values(quat(6, 2, -4, 2)));
    EXPECT_EQ(leaf_values(last(m)), values(quat(0, 1, 4, -5)));
}

namespace {
// The cofactor differences (p − q) of a cross-product step: Sum nodes of a
// number leaf and the negation of a number leaf.
std::vector<std::pair<Number, Number>> cofactor_differences(const Expr& cross) {
    std::vector<std::pair<Number, Number>> out;
    for (const ExprNode* n : nodes_where(cross, [](const ExprNode& node) {
             return node.kind == ExprKind::Sum && node.children.size() == 2 &&
                    node.children[0]->kind == ExprKind::Number && node.children[1]->kind == ExprKind::Negate &&
                    node.children[1]->children[0]->kind == ExprKind::Number;
         })) {
        out.emplace_back(n->children[0]->number, n->children[1]->children[0]->number);
    }
    return out;
}

std::vector<std::vector<Number>> minors(const Expr& cross) {
    std::vector<std::vector<Number>> out;
    for (const ExprNode* n : nodes_where(cross, [](const ExprNode& node) {
             return node.kind == ExprKind::Matrix && node.bars && node.rows == 2;
         })) {
        std::vector<Number> cells;
        for (const auto& c : n->children) cells.push_back(leaf(c));
        out.push_back(cells);
    }
    return out;
}
} // namespace

TEST(Chapter5, Example5_c_1_Product) {
    const Solution s = solve(with_q(Kind::Product, {quat(2, 1, 0, 1), quat(3, 1, 2, 1)}));
    EXPECT_EQ(s.answer.values, values(quat(4, 3, 4, 7)));
    EXPECT_EQ(values(quat(2, 1, 0, 1) * quat(3, 1, 2, 1)), values(quat(4, 3, 4, 7)));

    // a₁ = 2, v⃗₁ = (1,0,1), a₂ = 3, v⃗₂ = (1,2,1)
    const Expr& parts = find_step(s.steps, "product.parts").math;
    ASSERT_EQ(parts->kind, ExprKind::List);
    EXPECT_EQ(leaf(last(parts->children[0])), Number(2));
    EXPECT_EQ(leaf_values(last(parts->children[1])), values(vec(1, 0, 1)));
    EXPECT_EQ(leaf(last(parts->children[2])), Number(3));
    EXPECT_EQ(leaf_values(last(parts->children[3])), values(vec(1, 2, 1)));

    // [(2)(3) − v⃗₁•v⃗₂, …] = [6 − v⃗₁•v⃗₂, …]
    const Step& sub = find_step(s.steps, "product.substitute");
    const Expr& first = item(sub.math, 2)->children[0];
    ASSERT_EQ(first->kind, ExprKind::Sum);
    ASSERT_EQ(first->children[0]->kind, ExprKind::Product);
    EXPECT_EQ(leaf(first->children[0]->children[0]->children[0]), Number(2));
    EXPECT_EQ(leaf(first->children[0]->children[1]->children[0]), Number(3));
    EXPECT_EQ(leaf(item(sub.math, 3)->children[0]->children[0]), Number(6));

    // The dot and the cross product are substeps of the substitution.
    std::set<std::string> nested;
    for (const auto& st : sub.substeps) nested.insert(st.phrase);
    EXPECT_TRUE(nested.contains("product.dot"));
    EXPECT_TRUE(nested.contains("product.cross"));
    EXPECT_TRUE(nested.contains("product.scale"));

    // 3v⃗₁ = 3(1,0,1) = (3,0,3), 2v⃗₂ = 2(1,2,1) = (2,4,2)
    const Expr& scale = find_step(s.steps, "product.scale").math;
    EXPECT_EQ(leaf_values(last(scale->children[0])), values(vec(3, 0, 3)));
    EXPECT_EQ(leaf_values(last(scale->children[1])), values(vec(2, 4, 2)));

    // v⃗₁•v⃗₂ = (1)(1) + (0)(2) + (1)(1) = 2
    const Expr& d = find_step(s.steps, "product.dot").math;
    const std::vector<std::pair<Number, Number>> pairs{{1, 1}, {0, 2}, {1, 1}};
    EXPECT_EQ(factor_pairs(item(d, 2)), pairs);
    EXPECT_EQ(leaf(last(d)), Number(2));

    // v⃗₁×v⃗₂ = |i j k; 1 0 1; 1 2 1| = |0 1; 2 1|i⃗ − |1 1; 1 1|j⃗ + |1 0; 1 2|k⃗
    //        = (0 − 2)i⃗ − (1 − 1)j⃗ + (2 − 0)k⃗ = −2i⃗ + 2k⃗ = (−2, 0, 2)
    const Expr& c = find_step(s.steps, "product.cross").math;
    const Expr& det = item(c, 1);
    ASSERT_EQ(det->kind, ExprKind::Matrix);
    EXPECT_TRUE(det->bars);
    EXPECT_TRUE(det->sign_row);
    EXPECT_EQ(det->rows, 3);
    const std::vector<std::vector<Number>> expected_minors{{0, 1, 2, 1}, {1, 1, 1, 1}, {1, 0, 1, 2}};
    EXPECT_EQ(minors(c), expected_minors);
    const std::vector<std::pair<Number, Number>> diffs{{0, 2}, {1, 1}, {2, 0}};
    EXPECT_EQ(cofactor_differences(c), diffs);
    const Expr& simplified = item(c, 4); // −2i⃗ + 2k⃗: the zero j⃗ term is dropped
    ASSERT_EQ(simplified->kind, ExprKind::Sum);
    ASSERT_EQ(simplified->children.size(), 2u);
    EXPECT_EQ(simplified->children[0]->kind, ExprKind::Negate);
    EXPECT_EQ(leaf_values(last(c)), values(vec(-2, 0, 2)));

    // [6 − 2, (2,4,2) + (3,0,3) + (−2,0,2)] = [4, 3, 4, 7]
    const Expr& r = find_step(s.steps, "product.result").math;
    const Expr& pieces = item(r, 2);
    EXPECT_EQ(numbers_in(pieces->children[0]), (std::vector<Number>{6, 2}));
    ASSERT_EQ(pieces->children[1]->kind, ExprKind::Sum);
    EXPECT_EQ(leaf_values(pieces->children[1]->children[0]), values(vec(2, 4, 2)));
    EXPECT_EQ(leaf_values(pieces->children[1]->children[1]), values(vec(3, 0, 3)));
    EXPECT_EQ(leaf_values(pieces->children[1]->children[2]), values(vec(-2, 0, 2)));
    EXPECT_EQ(leaf_values(last(r)), values(quat(4, 3, 4, 7)));
}

TEST(Chapter5, Example5_c_2_Product) {
    const Solution s = solve(with_q(Kind::Product, {quat(5, 1, 1, 3), quat(2, 2, 0, 1)}));
    EXPECT_EQ(s.answer.values, values(quat(5, 13, 7, 9)));
    EXPECT_EQ(leaf(last(find_step(s.steps, "product.dot").math)), Number(5));
    const Expr& scale = find_step(s.steps, "product.scale").math;
    EXPECT_EQ(leaf_values(last(scale->children[0])), values(vec(2, 2, 6)));  // 2v⃗₁
    EXPECT_EQ(leaf_values(last(scale->children[1])), values(vec(10, 0, 5))); // 5v⃗₂
    const Expr& c = find_step(s.steps, "product.cross").math;
    const std::vector<std::vector<Number>> expected_minors{{1, 3, 0, 1}, {1, 3, 2, 1}, {1, 1, 2, 0}};
    EXPECT_EQ(minors(c), expected_minors);
    const std::vector<std::pair<Number, Number>> diffs{{1, 0}, {1, 6}, {0, 2}};
    EXPECT_EQ(cofactor_differences(c), diffs);
    // i⃗ + 5j⃗ − 2k⃗: coefficient 1 not written.
    const Expr& simplified = item(c, 4);
    ASSERT_EQ(simplified->children.size(), 3u);
    EXPECT_EQ(simplified->children[0]->kind, ExprKind::Symbol);
    EXPECT_EQ(simplified->children[2]->kind, ExprKind::Negate);
    EXPECT_EQ(leaf_values(last(c)), values(vec(1, 5, -2)));
    EXPECT_EQ(numbers_in(item(find_step(s.steps, "product.result").math, 2)->children[0]),
              (std::vector<Number>{10, 5}));
}
