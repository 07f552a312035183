// Golden and property tests of kind axis-angle (issue 16): the axis and angle of the
// rotation a quaternion performs, section 6 read backwards. The expected values are
// worked out here by hand, in the comments, from q = [cos(θ/2), v̂ sin(θ/2)]:
//   θ = 2·acos(w), sin(θ/2) = √(1 − w²), v̂ = v⃗/sin(θ/2),
// after q/L(q) when N(q) ≠ 1 and −q when w < 0 (the same rotation; θ in [0°, 180°]).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/chapter_fixtures.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/math/trig.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "support/random_inputs.hpp"

using namespace qtutor;
using namespace qtutor::testing;

namespace {

Solution solve_q(const std::string& text) { return solve(read_problem(Kind::AxisAngle, {text})); }

std::size_t count_steps(const Solution& s, const std::string& phrase) { return all_steps(s.steps, phrase).size(); }

std::vector<Number> axis_angle(const Vec3& axis, Number degrees) { return {axis.x, axis.y, axis.z, std::move(degrees)}; }

CheckResult check_q(const std::string& q, const std::string& answer) {
    const Solution s = solve_q(q);
    return check_answer(s, answer, default_check_policy(Kind::AxisAngle));
}

} // namespace

TEST(ChapterAxisAngle, AUnitQuaternionTurnsBy120DegreesAboutTheDiagonal) {
    // q = [1/2, 1/2, 1/2, 1/2]: N(q) = 4·1/4 = 1, w = 1/2 ≥ 0. θ = 2·acos(1/2) = 2·60° = 120°;
    // sin(60°) = √(1 − 1/4) = √(3/4) = √3/2; v̂ = (1/2, 1/2, 1/2)/(√3/2) = (1/√3, 1/√3, 1/√3)
    // = (√3/3, √3/3, √3/3).
    const Solution s = solve_q("[1/2,1/2,1/2,1/2]");
    const Number c = root(3, Rational(1, 3));
    EXPECT_EQ(s.answer.shape, AnswerShape::AxisAngle);
    EXPECT_EQ(s.answer.values, axis_angle(vec(c, c, c), 120));
    EXPECT_EQ(count_steps(s, "axis_angle.normalize"), 0U);
    EXPECT_EQ(count_steps(s, "axis_angle.negate"), 0U);
    for (const char* phrase : {"axis_angle.components", "axis_angle.angle", "axis_angle.half_sin", "axis_angle.axis"}) {
        EXPECT_EQ(count_steps(s, phrase), 1U) << phrase;
    }
    // sin(θ/2) = √3/2 ends its step, exactly.
    EXPECT_EQ(leaf(last(find_step(s.steps, "axis_angle.half_sin").math)), root(3, Rational(1, 2)));
}

TEST(ChapterAxisAngle, NotUnitAndWNegativeIsNormalizedThenNegated) {
    // q = [−2, 0, 0, 2]: N(q) = 4 + 4 = 8, L(q) = 2√2, q̂ = [−√2/2, 0, 0, √2/2]; w < 0, so
    // −q̂ = [√2/2, 0, 0, −√2/2]. θ = 2·acos(√2/2) = 2·45° = 90°; sin 45° = √(1 − 1/2) = √2/2;
    // v̂ = (0, 0, −√2/2)/(√2/2) = (0, 0, −1): a quarter turn about −z.
    const Solution s = solve_q("[-2,0,0,2]");
    EXPECT_EQ(s.answer.values, axis_angle(vec(0, 0, -1), 90));
    EXPECT_EQ(count_steps(s, "axis_angle.normalize"), 1U);
    EXPECT_EQ(count_steps(s, "normalize.divide"), 1U);
    EXPECT_EQ(count_steps(s, "axis_angle.negate"), 1U);
    // The normalization comes first, the sign next.
    ASSERT_GE(s.steps.size(), 2U);
    EXPECT_EQ(s.steps[0].phrase, "axis_angle.normalize");
    EXPECT_EQ(s.steps[1].phrase, "axis_angle.negate");
}

TEST(ChapterAxisAngle, AHalfTurnHasSinOneAndTheVectorPartIsTheAxis) {
    // q = [0, 1/3, 2/3, 2/3]: N = (1 + 4 + 4)/9 = 1, w = 0: θ = 2·acos(0) = 2·90° = 180°,
    // sin 90° = √(1 − 0) = 1, v̂ = v⃗ = (1/3, 2/3, 2/3).
    const Solution s = solve_q("[0,1/3,2/3,2/3]");
    EXPECT_EQ(s.answer.values, axis_angle(vec(frac(1, 3), frac(2, 3), frac(2, 3)), 180));
    EXPECT_EQ(count_steps(s, "axis_angle.negate"), 0U);
}

TEST(ChapterAxisAngle, ANestedRootDenests) {
    // q = [cos 15°, 0, 0, sin 15°] = [(√6 + √2)/4, 0, 0, (√6 − √2)/4] (30° about z):
    // w² = (8 + 2√12)/16 = (2 + √3)/4, 1 − w² = (2 − √3)/4, √ = (√6 − √2)/4 = sin 15° exactly;
    // θ = 2·acos((√6 + √2)/4) = 2·15° = 30°; v̂ = (0, 0, 1).
    const Number c = root(6, Rational(1, 4)) + root(2, Rational(1, 4));
    const Number s15 = root(6, Rational(1, 4)) - root(2, Rational(1, 4));
    const Solution s = solve(with_q(Kind::AxisAngle, {quat(c, 0, 0, s15)}));
    EXPECT_EQ(s.answer.values, axis_angle(vec(0, 0, 1), 30));
    EXPECT_TRUE(s.answer.values[3].is_exact());
    EXPECT_EQ(leaf(last(find_step(s.steps, "axis_angle.half_sin").math)), s15);
}

TEST(ChapterAxisAngle, AnAngleWithNoExactFormIsADecimal) {
    // q = [3/5, 0, 4/5, 0]: N = 9/25 + 16/25 = 1. θ = 2·acos(0.6) = 2·53.130102...° =
    // 106.260204...° (no multiple of 15°: approximate); sin(θ/2) = √(1 − 9/25) = 4/5 exactly,
    // v̂ = (0, 4/5, 0)/(4/5) = (0, 1, 0) exactly.
    const Solution s = solve_q("[3/5,0,4/5,0]");
    EXPECT_EQ((std::vector<Number>{s.answer.values[0], s.answer.values[1], s.answer.values[2]}),
              (std::vector<Number>{0, 1, 0}));
    EXPECT_FALSE(s.answer.values[3].is_exact());
    EXPECT_NEAR(s.answer.values[3].to_double(), 2 * std::acos(0.6) * degrees_per_radian, 1e-9);
    EXPECT_NEAR(s.answer.values[3].to_double(), 106.2602047, 1e-6);
}

TEST(ChapterAxisAngle, NoTurnAndTheZeroQuaternionAreRefused) {
    // q = [1, 0, 0, 0] and [−3, 0, 0, 0] (−q normalized is [1, 0, 0, 0]) turn by θ = 0: no axis.
    for (const char* q : {"[1,0,0,0]", "[-3,0,0,0]", "[0,0,0,0]"}) {
        EXPECT_THROW((void)solve_q(q), MathError) << q;
    }
    try {
        (void)solve_q("[1,0,0,0]");
    } catch (const MathError& e) {
        EXPECT_NE(std::string(e.what()).find("no axis"), std::string::npos) << e.what();
    }
}

TEST(ChapterAxisAngle, GivesBackTheAxisAndAngleOfRotationOnExactInputs) {
    // axis-angle of rotation(v̂, θ) is (v̂, θ) for 0 < θ < 180°, and so it is for −q (w < 0) and
    // for k·q (not unit): exactly for multiples of 30°, within 1e-9 for other whole degrees.
    RandomInputs random(616);
    int exact = 0;
    for (int i = 0; i < 1500; ++i) {
        const Vec3 axis = random.axis();
        // Multiples of 30°: θ/2 a multiple of 15°, so q is exact; else any whole degree.
        const std::int64_t degrees = i % 2 == 0 ? 30 * random.integer(1, 5) : random.integer(1, 179);
        const Angle angle = Angle::from_degrees(Number(degrees));
        const Quaternion q = rotation_quaternion(axis, angle);
        const Vec3 unit = normalized(axis);
        for (const Quaternion& input : {q, -q, Number(random.integer(2, 5)) * q, Number(Rational(-1, 3)) * q}) {
            const Answer a = solve(with_q(Kind::AxisAngle, {input})).answer;
            ASSERT_EQ(a.values.size(), 4U);
            if (a.values[3].is_exact() && unit.x.is_exact() && a.values[0].is_exact()) {
                EXPECT_EQ(a.values, axis_angle(unit, Number(degrees))) << i;
                ++exact;
            } else {
                for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(a.values[c].to_double(), unit.components()[c].to_double(), 1e-9) << i;
                EXPECT_NEAR(a.values[3].to_double(), static_cast<double>(degrees), 1e-9) << i;
            }
            EXPECT_GE(a.values[3].to_double(), 0.0);
            EXPECT_LE(a.values[3].to_double(), 180.0);
        }
    }
    // The multiples of 30° (half of the draws, four inputs each) stay exact.
    EXPECT_GE(exact, 4 * 700);
}

TEST(ChapterAxisAngle, CheckAcceptsEitherAxisAtAHalfTurnOnly) {
    // q = [0, 0, 0, 1]: 180° about z; −z is as right. q = [√2/2, 0, 0, √2/2]: 90° about z;
    // (0, 0, −1) with 90° is another rotation.
    EXPECT_EQ(check_q("[0,0,0,1]", "(0,0,1), 180").verdict, Verdict::Correct);
    const CheckResult flipped = check_q("[0,0,0,1]", "(0,0,-1), 180°");
    EXPECT_EQ(flipped.verdict, Verdict::Correct);
    EXPECT_EQ(flipped.notes, (std::vector<std::string>{"negated_axis_half_turn"}));
    EXPECT_NE(check_q("[sqrt(2)/2,0,0,sqrt(2)/2]", "(0,0,-1), 90").verdict, Verdict::Correct);
    // (−v̂, 360° − θ) is the same rotation, but outside [0°, 180°]: the named mistake.
    const CheckResult beyond = check_q("[sqrt(2)/2,0,0,sqrt(2)/2]", "(0,0,-1), 270");
    EXPECT_EQ(beyond.verdict, Verdict::Incorrect);
    EXPECT_EQ(beyond.mistake.value_or("(none)"), "axis_angle.over_half_turn");
}

TEST(ChapterAxisAngle, CheckReadsTheWrittenFormsAndCreditsANonUnitAxisWithANote) {
    // q = [0, 1/3, 2/3, 2/3] is not the example: take 90° about (1, 2, 2):
    // q = [√2/2, (√2/2)(1/3, 2/3, 2/3)] = [√2/2, √2/6, √2/3, √2/3].
    const std::string q = "[sqrt(2)/2, sqrt(2)/6, sqrt(2)/3, sqrt(2)/3]";
    for (const char* written : {"axis (1,2,2)/3, angle 90", "(1/3,2/3,2/3), 90°", "v̂ = (1/3, 2/3, 2/3), θ = 90°",
                                "(0.3333, 0.6667, 0.6667) and 90.0", "axis: (1,2,2)/3; angle: pi/2"}) {
        EXPECT_EQ(check_q(q, written).verdict, Verdict::Correct) << written;
    }
    // (1, 2, 2) points the right way but is no unit vector: the angle's half of the credit, named.
    const CheckResult r = check_q(q, "(1,2,2), 90");
    EXPECT_EQ(r.verdict, Verdict::PartiallyCorrect);
    EXPECT_DOUBLE_EQ(r.score, 0.5);
    EXPECT_EQ(r.notes, (std::vector<std::string>{"axis_not_unit"}));
    // The named mistakes: acos(w) = 45° undoubled; v⃗ = (√2/6, √2/3, √2/3) undivided; radians.
    EXPECT_EQ(check_q(q, "(1,2,2)/3, 45").mistake.value_or("(none)"), "axis_angle.no_double");
    EXPECT_EQ(check_q(q, "(sqrt(2)/6, sqrt(2)/3, sqrt(2)/3), 90").mistake.value_or("(none)"), "axis_angle.not_divided");
    EXPECT_EQ(check_q(q, "(1,2,2)/3, 1.5708").mistake.value_or("(none)"), "axis_angle.radians");
    // 1.5708 rad is 90°, said with the unit: right, with the note.
    EXPECT_EQ(check_q(q, "(1,2,2)/3, 1.5708 rad").verdict, Verdict::Correct);
    // Not an axis and an angle: one line saying what is expected.
    for (const char* bad : {"90", "(1,2,2)/3", "(1,2)/3, 90", "(1,2,2)/0, 90", "(1,2,2)/3, (1,2)"}) {
        const CheckResult b = check_q(q, bad);
        EXPECT_EQ(b.verdict, Verdict::Invalid) << bad;
        EXPECT_FALSE(b.message.empty()) << bad;
        EXPECT_EQ(b.message.find('\n'), std::string::npos) << bad;
    }
}
