// Golden and property tests of the two kinds issue 16 added: products of the units
// (section 1's rules) and the composition of two rotations (section 6, then 5.c).
// The expected values are worked out here by hand from the formulas, in the comments.
#include <array>
#include <string>
#include <utility>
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

Solution solve_text(Kind kind, const std::vector<std::string>& operands) { return solve(read_problem(kind, operands)); }

std::size_t count_steps(const Solution& s, const std::string& phrase) { return all_steps(s.steps, phrase).size(); }

} // namespace

// ---- units ---------------------------------------------------------------------

TEST(ChapterUnits, ProductsWorkedByHand) {
    // i j k: i j = k (ij = k), then k k = k² = −1.
    Solution s = solve_text(Kind::Units, {"i j k"});
    EXPECT_EQ(s.answer.values, (std::vector<Number>{-1, 0, 0, 0}));
    ASSERT_EQ(count_steps(s, "units.multiply"), 2U);
    EXPECT_EQ(count_steps(s, "units.signs"), 0U);
    // −j i: the sign in front, −(j i); j i = −(i j) = −k; so −(−k) = k.
    s = solve_text(Kind::Units, {"-j i"});
    EXPECT_EQ(s.answer.values, (std::vector<Number>{0, 0, 0, 1}));
    EXPECT_EQ(count_steps(s, "units.signs"), 1U);
    EXPECT_EQ(count_steps(s, "units.multiply"), 1U);
    // k k = k² = −1; i j = k.
    EXPECT_EQ(solve_text(Kind::Units, {"k k"}).answer.values, (std::vector<Number>{-1, 0, 0, 0}));
    EXPECT_EQ(solve_text(Kind::Units, {"i j"}).answer.values, (std::vector<Number>{0, 0, 0, 1}));
    // (−i)(−j) k j: signs (−1)(−1) = +1; i j = k, k k = −1, (−1) j = −j.
    s = solve_text(Kind::Units, {"(-i)(-j) k j"});
    EXPECT_EQ(s.answer.values, (std::vector<Number>{0, 0, -1, 0}));
    EXPECT_EQ(count_steps(s, "units.multiply"), 3U);
    // k i = j, then j j = −1, then (−1)(1) = −1 ... with 1 as a factor: k i j 1 = −1.
    EXPECT_EQ(solve_text(Kind::Units, {"kij1"}).answer.values, (std::vector<Number>{-1, 0, 0, 0}));
    // The chapter's own: i j k = −1, written with its arrows and Unicode minus: i⃗ j⃗ k⃗ and −i⃗·j⃗ (= −k).
    EXPECT_EQ(solve_text(Kind::Units, {"i\u20d7 j\u20d7 k\u20d7"}).answer.values, (std::vector<Number>{-1, 0, 0, 0}));
    EXPECT_EQ(solve_text(Kind::Units, {"\u2212i\u00b7j"}).answer.values, (std::vector<Number>{0, 0, 0, -1}));
}

TEST(ChapterUnits, BadInputIsAnInputError) {
    for (const std::string text : {"", "   ", "i x k", "2 i", "i j (k", "--i", "i j k l"}) {
        EXPECT_THROW((void)read_problem(Kind::Units, {text}), InputError) << text;
    }
    EXPECT_THROW((void)read_problem(Kind::Units, {std::string(200, 'i')}), InputError);
}

// The multiplication table of section 1, written out by hand: row a, column b is a·b
// as (sign, unit) with units 0 = 1, 1 = i, 2 = j, 3 = k.
TEST(ChapterUnits, AgreeWithTheMultiplicationTableForEveryProductOfUpToFourSignedUnits) {
    using Entry = std::pair<int, int>;
    const std::array<std::array<Entry, 4>, 4> table{{
        {{{1, 0}, {1, 1}, {1, 2}, {1, 3}}},    // 1·1 = 1, 1·i = i, 1·j = j, 1·k = k
        {{{1, 1}, {-1, 0}, {1, 3}, {-1, 2}}},  // i·1 = i, i² = −1, ij = k, ik = −j
        {{{1, 2}, {-1, 3}, {-1, 0}, {1, 1}}},  // j·1 = j, ji = −k, j² = −1, jk = i
        {{{1, 3}, {1, 2}, {-1, 1}, {-1, 0}}},  // k·1 = k, ki = j, kj = −i, k² = −1
    }};
    const auto as_quaternion = [](int sign, int unit) {
        std::vector<Number> c{0, 0, 0, 0};
        c[static_cast<std::size_t>(unit)] = Number(sign);
        return c;
    };
    int checked = 0;
    for (int n = 1; n <= 4; ++n) {
        int combinations = 1;
        for (int i = 0; i < n; ++i) combinations *= 8;
        for (int code = 0; code < combinations; ++code) {
            Problem p;
            p.kind = Kind::Units;
            int sign = 1;
            int unit = -1;
            int rest = code;
            for (int i = 0; i < n; ++i) {
                const int factor_sign = rest % 2 == 0 ? 1 : -1;
                const int factor_unit = (rest / 2) % 4;
                rest /= 8;
                const std::vector<Number> c = as_quaternion(factor_sign, factor_unit);
                p.units.push_back(quat(c[0], c[1], c[2], c[3]));
                if (unit < 0) {
                    sign = factor_sign;
                    unit = factor_unit;
                } else {
                    const Entry e = table[static_cast<std::size_t>(unit)][static_cast<std::size_t>(factor_unit)];
                    sign *= factor_sign * e.first;
                    unit = e.second;
                }
            }
            const Solution s = solve(p);
            ASSERT_EQ(s.answer.values, as_quaternion(sign, unit)) << "code " << code << " of " << n;
            ASSERT_EQ(count_steps(s, "units.multiply"), static_cast<std::size_t>(n - 1));
            ASSERT_EQ(solve_answer(p).values, s.answer.values);
            ++checked;
        }
    }
    EXPECT_EQ(checked, 8 + 64 + 512 + 4096);
}

// ---- compose -------------------------------------------------------------------

TEST(ChapterCompose, NinetyAboutXThenNinetyAboutZ) {
    // Section 6: q₁ = [cos 45°, sin 45° (1, 0, 0)] = [√2/2, √2/2, 0, 0]; q₂ = [√2/2, 0, 0, √2/2].
    // Section 5.c with a₁ = √2/2, v⃗₁ = (0, 0, √2/2) (of q₂) and a₂ = √2/2, v⃗₂ = (√2/2, 0, 0) (of q₁):
    // a₁a₂ − v⃗₁ • v⃗₂ = 1/2 − 0; a₁v⃗₂ + a₂v⃗₁ + v⃗₁ × v⃗₂ = (1/2, 0, 0) + (0, 0, 1/2) + (0, 1/2, 0).
    // q = q₂q₁ = [1/2, 1/2, 1/2, 1/2]: 120° about (1, 1, 1), which takes y to z as the two turns do.
    const Solution s = solve_text(Kind::Compose, {"(1,0,0)", "90", "(0,0,1)", "90"});
    const Number h = frac(1, 2);
    EXPECT_EQ(s.answer.values, (std::vector<Number>{h, h, h, h}));
    const Number r = root(2, Rational(1, 2));
    EXPECT_EQ(leaf_values(last(find_step(s.steps, "compose.first_rotation").math)), (std::vector<Number>{r, r, 0, 0}));
    EXPECT_EQ(leaf_values(last(find_step(s.steps, "compose.second_rotation").math)), (std::vector<Number>{r, 0, 0, r}));
    // The rotation steps and the product steps are section 6's and 5.c's own.
    EXPECT_EQ(find_step(s.steps, "compose.first_rotation").substeps.front().phrase, "rotation.formula");
    EXPECT_EQ(find_step(s.steps, "compose.product").substeps.front().phrase, "product.formula");
    // Axis words as solve reads them elsewhere.
    EXPECT_EQ(solve_text(Kind::Compose, {"x-axis", "90", "k", "pi/2"}).answer.values, s.answer.values);
}

TEST(ChapterCompose, HalfTurnAboutZThenQuarterTurnAboutX) {
    // q₁ = [cos 90°, sin 90° (0, 0, 1)] = [0, 0, 0, 1]; q₂ = [√2/2, √2/2, 0, 0].
    // q₂q₁: a₁a₂ − v⃗₁ • v⃗₂ = (√2/2)(0) − 0 = 0; a₁v⃗₂ = (√2/2)(0, 0, 1) = (0, 0, √2/2);
    // a₂v⃗₁ = 0; v⃗₁ × v⃗₂ = (√2/2, 0, 0) × (0, 0, 1) = (0, −√2/2, 0). q = [0, 0, −√2/2, √2/2].
    const Solution s = solve_text(Kind::Compose, {"(0,0,1)", "180", "(1,0,0)", "90"});
    const Number r = root(2, Rational(1, 2));
    EXPECT_EQ(s.answer.values, (std::vector<Number>{0, 0, -r, r}));
}

TEST(ChapterCompose, EqualsTheProductOfTheTwoRotationsAndTurnsVectorsAsTheyDoInTurn) {
    RandomInputs random(1616);
    for (int n = 0; n < 300; ++n) {
        Problem p;
        p.kind = Kind::Compose;
        p.axis = random.axis();
        p.angle = random.exact_angle();
        p.axis2 = random.axis();
        p.angle2 = random.exact_angle();
        const Solution s = solve(p);
        // The two rotation quaternions as the rotation kind solves them, multiplied q₂q₁.
        const Solution r1 = solve(with_axis(Kind::Rotation, *p.axis, p.angle->degrees));
        const Solution r2 = solve(with_axis(Kind::Rotation, *p.axis2, p.angle2->degrees));
        const auto& a = r1.answer.values;
        const auto& b = r2.answer.values;
        const Quaternion q1 = quat(a[0], a[1], a[2], a[3]);
        const Quaternion q2 = quat(b[0], b[1], b[2], b[3]);
        ASSERT_EQ(s.answer.values, values(q2 * q1)) << n;
        // A vector turned by q equals it turned by q₁ and then by q₂ (kind rotate, twice).
        const Quaternion q = quat(s.answer.values[0], s.answer.values[1], s.answer.values[2], s.answer.values[3]);
        const Vec3 u = random.vector();
        Problem first;
        first.kind = Kind::Rotate;
        first.axis = p.axis;
        first.angle = p.angle;
        first.vector = u;
        const auto& once = solve(first).answer.values;
        Problem second;
        second.kind = Kind::Rotate;
        second.axis = p.axis2;
        second.angle = p.angle2;
        second.vector = vec(once[0], once[1], once[2]);
        ASSERT_EQ(solve(second).answer.values, values(rotate(q, u))) << n;
    }
}
