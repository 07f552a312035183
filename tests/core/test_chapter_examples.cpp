// Golden tests: every worked example of chapter 7, solved by qtutor::solve, with
// the chapter's known slips corrected. Expected values are written out here by
// hand (from the chapter and from the formulas), never copied from the program.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/core/math/trig.hpp"

using namespace qtutor;

namespace {

// ---- numbers and problems -------------------------------------------------

Number root(std::int64_t n, Rational c = 1) { return Exact::sqrt_of(n, c); }
Number frac(std::int64_t p, std::int64_t q) { return Rational(p, q); }

Quaternion quat(Number w, Number x, Number y, Number z) { return Quaternion{w, x, y, z}; }
Vec3 vec(Number x, Number y, Number z) { return Vec3{x, y, z}; }

Problem with_q(Kind kind, std::vector<Quaternion> qs) {
    Problem p;
    p.kind = kind;
    p.quaternions = std::move(qs);
    return p;
}

Problem with_axis(Kind kind, Vec3 axis, Number degrees) {
    Problem p;
    p.kind = kind;
    p.axis = axis;
    p.angle = Angle::from_degrees(degrees);
    return p;
}

// ---- walking solutions and trees ------------------------------------------

void walk_steps(const std::vector<Step>& steps, const std::function<void(const Step&)>& visit) {
    for (const auto& s : steps) {
        visit(s);
        walk_steps(s.substeps, visit);
    }
}

// The first step with this phrase, searched depth first through substeps; throws when absent.
const Step& find_step(const std::vector<Step>& steps, const std::string& phrase) {
    const Step* found = nullptr;
    walk_steps(steps, [&](const Step& s) {
        if (!found && s.phrase == phrase) found = &s;
    });
    if (!found) throw std::runtime_error("no step " + phrase);
    return *found;
}

std::vector<const Step*> all_steps(const std::vector<Step>& steps, const std::string& phrase) {
    std::vector<const Step*> out;
    walk_steps(steps, [&](const Step& s) {
        if (s.phrase == phrase) out.push_back(&s);
    });
    return out;
}

void walk_expr(const Expr& e, const std::function<void(const ExprNode&)>& visit) {
    if (!e) return;
    visit(e.node());
    for (const auto& c : e->children) walk_expr(c, visit);
}

std::vector<const ExprNode*> nodes_where(const Expr& e, const std::function<bool(const ExprNode&)>& pred) {
    std::vector<const ExprNode*> out;
    walk_expr(e, [&](const ExprNode& n) {
        if (pred(n)) out.push_back(&n);
    });
    return out;
}

// The last item of a chain a = b = … = z.
const Expr& last(const Expr& chain) {
    if (!chain || chain->kind != ExprKind::Chain) throw std::runtime_error("not a chain");
    return chain->children.back();
}

const Expr& item(const Expr& chain, std::size_t i) {
    if (!chain || chain->kind != ExprKind::Chain || i >= chain->children.size()) throw std::runtime_error("no chain item");
    return chain->children[i];
}

// The values of a tuple or matrix whose cells are number leaves.
std::vector<Number> leaf_values(const Expr& e) {
    if (!e || (e->kind != ExprKind::Tuple && e->kind != ExprKind::Matrix)) throw std::runtime_error("not a literal");
    std::vector<Number> out;
    for (const auto& c : e->children) {
        if (c->kind != ExprKind::Number) throw std::runtime_error("cell is not a number leaf");
        out.push_back(c->number);
    }
    return out;
}

std::vector<NumberForm> leaf_forms(const Expr& e) {
    std::vector<NumberForm> out;
    for (const auto& c : e->children) out.push_back(c->form);
    return out;
}

Number leaf(const Expr& e) {
    if (!e || e->kind != ExprKind::Number) throw std::runtime_error("not a number leaf");
    return e->number;
}

std::vector<Number> values(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
std::vector<Number> values(const Vec3& v) { return {v.x, v.y, v.z}; }

bool has_relation(const Expr& e, Relation r) {
    return !nodes_where(e, [&](const ExprNode& n) {
                return n.kind == ExprKind::Chain &&
                       std::find(n.relations.begin(), n.relations.end(), r) != n.relations.end();
            }).empty();
}

// Every number leaf of a tree.
std::vector<Number> numbers_in(const Expr& e) {
    std::vector<Number> out;
    walk_expr(e, [&](const ExprNode& n) {
        if (n.kind == ExprKind::Number) out.push_back(n.number);
    });
    return out;
}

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

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

} // namespace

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
