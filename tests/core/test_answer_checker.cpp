#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "support/answer_text.hpp"

using namespace qtutor;

namespace {

// A problem read as `qtutor solve` reads it, with the solver's answer.
struct Item {
    Problem problem;
    Answer answer;
};

Item item(Kind kind, const std::vector<std::string>& operands) {
    Item i;
    i.problem = read_problem(kind, operands);
    i.answer = solve(i.problem).answer;
    return i;
}

CheckResult check(const Item& i, std::string_view text, const CheckPolicy& policy) {
    return check_answer(i.problem, i.answer, text, policy);
}

CheckResult check(const Item& i, std::string_view text) { return check(i, text, default_check_policy(i.problem.kind)); }

bool correct(const Item& i, std::string_view text, const CheckPolicy& policy) {
    return check(i, text, policy).verdict == Verdict::Correct;
}
bool correct(const Item& i, std::string_view text) { return check(i, text).verdict == Verdict::Correct; }

CheckPolicy figures(int n) {
    CheckPolicy p;
    p.significant_figures = n;
    return p;
}

bool has_note(const CheckResult& r, std::string_view note) {
    return std::find(r.notes.begin(), r.notes.end(), note) != r.notes.end();
}

std::vector<bool> correctness(const CheckResult& r) {
    std::vector<bool> c;
    for (const auto& comp : r.components) c.push_back(comp.correct);
    return c;
}

// Which components earn their share; a credited component is always a right one.
std::vector<bool> credit(const CheckResult& r) {
    std::vector<bool> c;
    for (const auto& comp : r.components) {
        EXPECT_TRUE(comp.correct || !comp.credited) << comp.name;
        c.push_back(comp.credited);
    }
    return c;
}

std::vector<std::string> names(const CheckResult& r) {
    std::vector<std::string> n;
    for (const auto& comp : r.components) n.push_back(comp.name);
    return n;
}

// Example 6.1 with the axis it solves with: [√2/2, 1/2, 0, 1/2].
Item rotation_6_1() { return item(Kind::Rotation, {"(1,0,1)", "90"}); }
// Example 7.1: acos(1/√6) = 65.905157…°.
Item angle_7_1() { return item(Kind::Angle, {"[2/sqrt(6), 1/sqrt(6), 0, -1/sqrt(6)]", "[1/2, 1/2, -1/2, 1/2]"}); }
// A dot product whose value is √2/2 = 0.70710678…
Item dot_root2() { return item(Kind::Dot, {"[sqrt(2)/2, 1/2, 0, 1/2]", "[1, 0, 0, 0]"}); }

} // namespace

TEST(AnswerCheckerExact, EveryExactNotationOfTheAnswerIsCorrect) {
    const Item r = rotation_6_1();
    for (const char* text : {"[\u221A2/2, 1/2, 0, 1/2]", "[1/\u221A2, 0.5, 0, 1/2]", "[0.5*sqrt(2), 1/2, 0, 0.5]",
                             "\\left[\\frac{1}{\\sqrt{2}}, \\frac{1}{2}, 0, \\frac{1}{2}\\right]",
                             "\u221A2/2 + 1/2 i + 1/2 k", "[sqrt(2)/2, (1/2, 0, 1/2)]", "q = (\u221A2/2, 1/2, 0, 1/2)",
                             "[0.707, 0.5, 0, 0.5]"}) {
        const CheckResult c = check(r, text);
        EXPECT_EQ(c.verdict, Verdict::Correct) << text << ": " << c.message;
        EXPECT_DOUBLE_EQ(c.score, 1.0) << text;
        EXPECT_FALSE(c.mistake.has_value()) << text;
        EXPECT_TRUE(c.notes.empty()) << text;
    }
    // Exact but not equal is wrong, whatever the digits: 0.7·√2 = 0.98995.
    EXPECT_EQ(check(r, "[0.7*sqrt(2), 1/2, 0, 1/2]").verdict, Verdict::PartiallyCorrect);
}

TEST(AnswerCheckerExact, IntegersAndTheirDecimalsAreExact) {
    const Item n = item(Kind::Norm, {"[1,0,2,-3]"});
    EXPECT_TRUE(correct(n, "14"));
    EXPECT_TRUE(correct(n, "14.0"));
    EXPECT_TRUE(correct(n, "N(q) = 1 + 0 + 4 + 9 = 14"));
    EXPECT_FALSE(correct(n, "15"));
    EXPECT_FALSE(correct(n, "14.1"));
    EXPECT_EQ(check(n, "15").verdict, Verdict::Incorrect);
}

TEST(AnswerCheckerTolerance, DecimalsAgainstAnExactValueAtTheEdge) {
    const Item d = dot_root2(); // √2/2 = 0.7071067…
    EXPECT_TRUE(correct(d, "0.707"));
    EXPECT_TRUE(correct(d, "0.7071"));
    EXPECT_TRUE(correct(d, "0.70711"));
    EXPECT_TRUE(correct(d, "0.707107"));
    // Within half a unit of the third figure, 0.0005: digits beyond it are not held against the student.
    EXPECT_TRUE(correct(d, "0.7072"));
    EXPECT_TRUE(correct(d, "0.70710"));
    EXPECT_TRUE(correct(d, "0.70760")); // 0.000493 above
    EXPECT_FALSE(correct(d, "0.70761")); // 0.000503 above
    EXPECT_TRUE(correct(d, "0.70661")); // 0.000497 below
    EXPECT_FALSE(correct(d, "0.70660")); // 0.000507 below
    EXPECT_FALSE(correct(d, "0.708"));
    EXPECT_FALSE(correct(d, "-0.707"));
    const CheckResult coarse = check(d, "0.71");
    EXPECT_EQ(coarse.verdict, Verdict::Incorrect);
    EXPECT_TRUE(has_note(coarse, "too_few_significant_figures"));
    EXPECT_FALSE(has_note(check(d, "0.72"), "too_few_significant_figures"));
    // Configurable in the key.
    EXPECT_TRUE(correct(d, "0.71", figures(2)));
    EXPECT_FALSE(correct(d, "0.7", figures(2)));
    EXPECT_TRUE(correct(d, "0.7", figures(1)));
    EXPECT_FALSE(correct(d, "0.707", figures(4)));
    EXPECT_TRUE(correct(d, "0.7071", figures(4)));
    EXPECT_TRUE(correct(d, "0.70715", figures(4))); // 0.000043 above; the half unit is 0.00005
    EXPECT_FALSE(correct(d, "0.70716", figures(4))); // 0.000053 above
}

TEST(AnswerCheckerTolerance, ExactHalfwayValuesAcceptBothRoundings) {
    // 7/8 = 0.875 exactly: at two figures both 0.87 and 0.88 are half a unit away.
    const Item d = item(Kind::Dot, {"[7/8, 0, 0, 0]", "[1, 0, 0, 0]"});
    EXPECT_TRUE(correct(d, "0.87", figures(2)));
    EXPECT_TRUE(correct(d, "0.88", figures(2)));
    EXPECT_FALSE(correct(d, "0.86", figures(2)));
    EXPECT_FALSE(correct(d, "0.8699", figures(2))); // just outside the half unit, 0.005
    EXPECT_FALSE(correct(d, "0.8801", figures(2)));
    EXPECT_TRUE(correct(d, "0.874", figures(2)));
    EXPECT_TRUE(correct(d, "0.875"));
    // A power of ten: the third figure of 1/10 is 0.001, decided exactly.
    const Item tenth = item(Kind::Dot, {"[1/10, 0, 0, 0]", "[1, 0, 0, 0]"});
    EXPECT_TRUE(correct(tenth, "0.1005"));
    EXPECT_FALSE(correct(tenth, "0.1006"));
    EXPECT_TRUE(correct(tenth, "0.0995")); // exactly half a unit below
    EXPECT_FALSE(correct(tenth, "0.09949"));
}

TEST(AnswerCheckerTolerance, AbsoluteToleranceFromTheKey) {
    const Item d = dot_root2();
    CheckPolicy p;
    p.absolute_tolerance = 0.01;
    EXPECT_TRUE(correct(d, "0.7", p)); // 0.0071 away, one figure
    EXPECT_TRUE(correct(d, "0.715", p));
    EXPECT_FALSE(correct(d, "0.72", p)); // 0.0129 away
    EXPECT_TRUE(correct(d, "sqrt(2)/2", p));
    EXPECT_TRUE(correct(d, "1/sqrt(2) + 1/200", p)); // an exact value within the tolerance
}

TEST(AnswerCheckerTolerance, AnglesWithinATenthOfADegreeAtAnySize) {
    const Item a = angle_7_1(); // 65.905157…°
    EXPECT_TRUE(correct(a, "65.9"));
    EXPECT_TRUE(correct(a, "65.9\u00B0"));
    EXPECT_TRUE(correct(a, "\u03B8 \u2248 65.9 deg"));
    EXPECT_TRUE(correct(a, "65.91"));
    EXPECT_TRUE(correct(a, "65.905"));
    // ±0.1°: [65.805…, 66.005…].
    EXPECT_TRUE(correct(a, "66.0"));   // 0.095 above
    EXPECT_FALSE(correct(a, "66.01")); // 0.105 above
    EXPECT_TRUE(correct(a, "65.81"));
    EXPECT_FALSE(correct(a, "65.8")); // 0.105 below
    EXPECT_TRUE(correct(a, "66"));    // an integer within the tolerance is right
    // An integer is an exact claim: a wrong one is wrong, not rounded too coarsely.
    const CheckResult whole = check(a, "65");
    EXPECT_EQ(whole.verdict, Verdict::Incorrect);
    EXPECT_TRUE(whole.notes.empty());
    // The same ±0.1° at 135° (Example 7.3), where 3 significant figures would allow ±0.5°.
    const Item b = item(Kind::Angle, {"[sqrt(2)/2, 0, sqrt(2)/2, 0]", "[0, 0, -1, 0]"});
    EXPECT_TRUE(correct(b, "135.1"));
    EXPECT_FALSE(correct(b, "135.11"));
    EXPECT_TRUE(correct(b, "134.9"));
    EXPECT_FALSE(correct(b, "134.5"));
    EXPECT_FALSE(correct(b, "135.4"));
    // Configurable in the key.
    CheckPolicy wide;
    wide.angle_degrees = 0.5;
    EXPECT_TRUE(correct(a, "65.5", wide));
    EXPECT_FALSE(correct(a, "65.4", wide));
    CheckPolicy tolerant;
    tolerant.absolute_tolerance = 0.5;
    EXPECT_TRUE(correct(a, "65.5", tolerant));
    EXPECT_FALSE(correct(a, "65.4", tolerant));
}

TEST(AnswerCheckerTolerance, AnglesInRadiansAreCheckedInDegrees) {
    const Item a = angle_7_1(); // 1.1502619… rad; 0.1° is 0.0017453 rad
    const CheckResult r = check(a, "1.15 rad");
    EXPECT_EQ(r.verdict, Verdict::Correct);
    EXPECT_TRUE(has_note(r, "given_in_radians"));
    EXPECT_TRUE(correct(a, "1.150 rad"));
    EXPECT_TRUE(correct(a, "1.1503 radians"));
    EXPECT_TRUE(correct(a, "1.1519 rad"));  // 0.00164 rad = 0.094° above
    EXPECT_FALSE(correct(a, "1.1521 rad")); // 0.00184 rad = 0.105° above
    EXPECT_FALSE(correct(a, "1.16 rad"));
    EXPECT_FALSE(correct(a, "1.2 rad"));
    const Item b = item(Kind::Angle, {"[sqrt(2)/2, 0, sqrt(2)/2, 0]", "[0, 0, -1, 0]"}); // Example 7.3: 135°
    EXPECT_TRUE(correct(b, "135"));
    EXPECT_TRUE(correct(b, "135.0\u00B0"));
    EXPECT_TRUE(correct(b, "3\u03C0/4"));
    EXPECT_TRUE(correct(b, "3pi/4 rad"));
    EXPECT_TRUE(correct(b, "2.356 rad"));
    EXPECT_FALSE(correct(b, "\u03C0/2"));
}

TEST(AnswerCheckerTolerance, AVectorOrQuaternionIsJudgedByItsLargestComponent) {
    const Item v = item(Kind::Rotate, {"(1,0,0)", "90", "(0,1,2)"}); // u' = (0, −2, 1)
    // The 3rd figure of 2 is 0.01: every component within 0.005, the zero one too.
    EXPECT_TRUE(correct(v, "(0.004, -2.004, 0.996)"));
    EXPECT_TRUE(correct(v, "(0.005, -2.005, 0.995)")); // the half unit itself, decided exactly
    EXPECT_FALSE(correct(v, "(0.006, -2, 1)"));
    EXPECT_FALSE(correct(v, "(0, -2, 0.994)"));
    // Example 6.1's rotation, [0.7071…, 0.5, 0, 0.5]: the 3rd figure of 0.707 is 0.001.
    const Item r = rotation_6_1();
    EXPECT_TRUE(correct(r, "[0.707, 0.5, 0.0004, 0.5]"));
    EXPECT_TRUE(correct(r, "[0.7075, 0.5005, 0, 0.4995]"));
    EXPECT_FALSE(correct(r, "[0.707, 0.5, 0, 0.5006]"));
    // A matrix alike: 60° about z, largest component 1.
    const Item m = item(Kind::Matrix, {"[sqrt(3)/2, 0, 0, 1/2]"});
    EXPECT_TRUE(correct(m, "[[0.5, -0.866, 0.004], [0.866, 0.5, 0], [0, 0, 1]]"));
    EXPECT_FALSE(correct(m, "[[0.5, -0.866, 0.006], [0.866, 0.5, 0], [0, 0, 1]]"));
}

TEST(AnswerCheckerTolerance, IntegersAreExactClaimsNotRoundings) {
    // The unrotated vector for u' = (0, −2, 1): wrong, and no note about figures.
    const Item v = item(Kind::Rotate, {"(1,0,0)", "90", "(0,1,2)"});
    const CheckResult given = check(v, "(0, 1, 2)");
    EXPECT_EQ(given.verdict, Verdict::Incorrect);
    EXPECT_FALSE(has_note(given, "too_few_significant_figures"));
    // 1 for √2/2 = 0.707… claims 1; 0.7 is a rounding, too coarse.
    const Item d = dot_root2();
    EXPECT_TRUE(check(d, "1").notes.empty());
    EXPECT_TRUE(has_note(check(d, "0.7"), "too_few_significant_figures"));
}

TEST(AnswerCheckerNegated, MinusQIsTheSameRotation) {
    const Item r = rotation_6_1();
    for (const char* text : {"[-\u221A2/2, -1/2, 0, -1/2]", "[-0.707, -0.5, 0, -0.5]", "-\u221A2/2 - 1/2 i - 1/2 k"}) {
        const CheckResult c = check(r, text);
        EXPECT_EQ(c.verdict, Verdict::Correct) << text;
        EXPECT_DOUBLE_EQ(c.score, 1.0) << text;
        EXPECT_EQ(c.notes, (std::vector<std::string>{"negated_rotation"})) << text;
        EXPECT_FALSE(c.mistake.has_value()) << text;
    }
    // Not when the key refuses it: then only the zero component matches, which earns nothing.
    CheckPolicy strict = default_check_policy(Kind::Rotation);
    strict.accept_negated = false;
    const CheckResult c = check(r, "[-\u221A2/2, -1/2, 0, -1/2]", strict);
    EXPECT_EQ(c.verdict, Verdict::Incorrect);
    EXPECT_DOUBLE_EQ(c.score, 0.0);
    EXPECT_EQ(c.notes, (std::vector<std::string>{"negated_rotation_refused", "zeros_only"}));
    // Only rotations: −q of a product is simply wrong.
    const Item p = item(Kind::Product, {"[2,1,0,1]", "[3,1,2,1]"});
    const CheckResult minus = check(p, "[-4, -3, -4, -7]");
    EXPECT_EQ(minus.verdict, Verdict::Incorrect);
    EXPECT_TRUE(minus.notes.empty());
    EXPECT_TRUE(default_check_policy(Kind::Exp).accept_negated);
    EXPECT_FALSE(default_check_policy(Kind::Product).accept_negated);
    // A negated mistake is still named.
    const CheckResult full = check(r, "[0, -\u221A2/2, 0, -\u221A2/2]"); // −[cos 90°, v̂ sin 90°]
    EXPECT_EQ(full.mistake, "rotation.full_angle");
}

TEST(AnswerCheckerPartial, QuaternionComponents) {
    const Item p = item(Kind::Product, {"[2,1,0,1]", "[3,1,2,1]"}); // [4, 3, 4, 7]
    const CheckResult c = check(p, "[4, 3, 5, 7]");
    EXPECT_EQ(c.verdict, Verdict::PartiallyCorrect);
    EXPECT_DOUBLE_EQ(c.score, 0.75);
    EXPECT_EQ(names(c), (std::vector<std::string>{"w", "x", "y", "z"}));
    EXPECT_EQ(correctness(c), (std::vector<bool>{true, true, false, true}));
    EXPECT_FALSE(c.mistake.has_value());
    const CheckResult none = check(p, "[1, 1, 1, 1]");
    EXPECT_TRUE(none.notes.empty());
    EXPECT_EQ(none.verdict, Verdict::Incorrect);
    EXPECT_DOUBLE_EQ(none.score, 0.0);
    EXPECT_EQ(correctness(none), (std::vector<bool>(4, false)));
}

TEST(AnswerCheckerPartial, ZerosMatchingZerosAloneEarnNothing) {
    const Item v = item(Kind::Rotate, {"(1,0,0)", "90", "(0,1,2)"}); // u' = (0, −2, 1)
    const CheckResult zeros = check(v, "(0, 5, 7)");
    EXPECT_EQ(zeros.verdict, Verdict::Incorrect);
    EXPECT_DOUBLE_EQ(zeros.score, 0.0);
    EXPECT_EQ(correctness(zeros), (std::vector<bool>{true, false, false}));
    EXPECT_EQ(credit(zeros), (std::vector<bool>(3, false)));
    EXPECT_EQ(zeros.notes, (std::vector<std::string>{"zeros_only"}));
    // With a nonzero component right, the zero counts too.
    const CheckResult some = check(v, "(0, -2, 7)");
    EXPECT_EQ(some.verdict, Verdict::PartiallyCorrect);
    EXPECT_NEAR(some.score, 2.0 / 3.0, 1e-12);
    EXPECT_EQ(credit(some), (std::vector<bool>{true, true, false}));
    EXPECT_TRUE(some.notes.empty());
}

TEST(AnswerCheckerPartial, MatrixVectorAndPartsComponents) {
    const Item m = item(Kind::Matrix, {"[sqrt(3)/2, 0, 0, 1/2]"}); // 60° about z
    const CheckResult c = check(m, "[[1/2, -sqrt(3)/2, 0], [sqrt(3)/2, 1/2, 1], [0, 0, 1]]");
    EXPECT_EQ(c.verdict, Verdict::PartiallyCorrect);
    EXPECT_NEAR(c.score, 8.0 / 9.0, 1e-12);
    ASSERT_EQ(c.components.size(), 9U);
    EXPECT_EQ(c.components[5].name, "R[2][3]");
    EXPECT_FALSE(c.components[5].correct);
    EXPECT_EQ(c.components[0].name, "R[1][1]");
    EXPECT_EQ(c.components[8].name, "R[3][3]");
    for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(c.components[i].correct, i != 5) << i;
    EXPECT_TRUE(correct(m, "[[0.5, -0.866, 0], [0.866, 0.5, 0], [0, 0, 1]]"));

    const Item v = item(Kind::Rotate, {"(1,0,0)", "90", "(0,1,2)"}); // u' = (0, −2, 1)
    const CheckResult w = check(v, "(0, -2, 2)");
    EXPECT_NEAR(w.score, 2.0 / 3.0, 1e-12);
    EXPECT_EQ(names(w), (std::vector<std::string>{"x", "y", "z"}));
    EXPECT_EQ(correctness(w), (std::vector<bool>{true, true, false}));

    const Item parts = item(Kind::Parts, {"[5,3,1,7]"});
    const CheckResult vec_wrong = check(parts, "a = 5, v = (3, 1, 8)");
    EXPECT_EQ(vec_wrong.verdict, Verdict::PartiallyCorrect);
    EXPECT_NEAR(vec_wrong.score, 0.5 + 2.0 / 6.0, 1e-12);
    EXPECT_EQ(names(vec_wrong), (std::vector<std::string>{"real part", "vector part x", "vector part y", "vector part z"}));
    EXPECT_EQ(correctness(vec_wrong), (std::vector<bool>{true, true, true, false}));
    const CheckResult real_wrong = check(parts, "6, (3, 1, 7)");
    EXPECT_NEAR(real_wrong.score, 0.5, 1e-12);
    EXPECT_EQ(correctness(real_wrong), (std::vector<bool>{false, true, true, true}));
    EXPECT_TRUE(correct(parts, "[5, (3, 1, 7)]"));
}

TEST(AnswerCheckerMistakes, NamedWithTheComponentsThatAreWrong) {
    // Example 5.c.2 with the j cofactor added: the y component alone is wrong.
    const Item p = item(Kind::Product, {"[5,1,1,3]", "[2,2,0,1]"}); // [5, 13, 7, 9]
    // The components it gets right follow from the mistake's rule as well: no credit, and a note says why.
    const CheckResult c = check(p, "[5, 13, -3, 9]");
    EXPECT_EQ(c.verdict, Verdict::Incorrect);
    EXPECT_EQ(c.mistake, "product.j_cofactor_sign");
    EXPECT_DOUBLE_EQ(c.score, 0.0);
    EXPECT_EQ(correctness(c), (std::vector<bool>{true, true, false, true}));
    EXPECT_EQ(credit(c), (std::vector<bool>(4, false)));
    EXPECT_TRUE(has_note(c, "mistake_no_credit"));
    // The same answer with one more slip is no named mistake: its right components count.
    const CheckResult other = check(p, "[5, 13, -3, 8]");
    EXPECT_FALSE(other.mistake.has_value());
    EXPECT_DOUBLE_EQ(other.score, 0.5);
    // q₂q₁ of Example 5.c.1.
    const Item q = item(Kind::Product, {"[2,1,0,1]", "[3,1,2,1]"});
    EXPECT_EQ(check(q, "[4, 7, 4, 3]").mistake, "product.order");
    EXPECT_EQ(check(q, "4 + 7i + 4j + 3k").mistake, "product.order");
    // The length for the norm, in decimals too.
    const Item n = item(Kind::Norm, {"[1,0,2,-3]"});
    EXPECT_EQ(check(n, "sqrt(14)").mistake, "norm.is_length");
    EXPECT_EQ(check(n, "3.74").mistake, "norm.is_length");
    EXPECT_FALSE(check(n, "3.7").mistake.has_value()); // too few figures to tell
}

TEST(AnswerCheckerMistakes, AnglesGivenAsTheDotProductOrInRadians) {
    const Item a = angle_7_1();
    const CheckResult dot = check(a, "0.408");
    EXPECT_EQ(dot.verdict, Verdict::Incorrect);
    EXPECT_EQ(dot.mistake, "angle.no_acos");
    EXPECT_EQ(check(a, "1/\u221A6").mistake, "angle.no_acos");
    const CheckResult rad = check(a, "1.15");
    EXPECT_EQ(rad.verdict, Verdict::Incorrect);
    EXPECT_EQ(rad.mistake, "angle.radians");
    // With its unit the same number is the right angle.
    EXPECT_EQ(check(a, "1.15 rad").verdict, Verdict::Correct);
}

TEST(AnswerCheckerMistakes, AQuaternionForADotProductIsReadToNameTheMistake) {
    const Item d = item(Kind::Dot, {"[2,0,-3,1]", "[3,1,-2,1]"}); // Example 5.a.1, q₃ • q₂ = 13
    const Quaternion prod = d.problem.quaternions[0] * d.problem.quaternions[1];
    const std::string text = qtutor::testing::answer_text(AnswerShape::Quaternion, {prod.w, prod.x, prod.y, prod.z});
    const CheckResult c = check(d, text);
    EXPECT_EQ(c.verdict, Verdict::Incorrect);
    EXPECT_EQ(c.mistake, "dot.as_product");
    EXPECT_DOUBLE_EQ(c.score, 0.0);
    ASSERT_EQ(c.components.size(), 1U);
    EXPECT_FALSE(c.components[0].correct);
    EXPECT_EQ(check(d, qtutor::testing::number_text(prod.w)).mistake, "dot.as_product");
    // Another quaternion is not graded: it has the wrong shape.
    const CheckResult other = check(d, "[1, 2, 3, 4]");
    EXPECT_EQ(other.verdict, Verdict::Invalid);
    EXPECT_NE(other.message.find("expected a number such as 14; this reads as a quaternion"), std::string::npos);
    EXPECT_EQ(other.position, 0U);
}

TEST(AnswerCheckerInvalid, UnreadableAnswersAreNeverWrong) {
    const Item p = item(Kind::Product, {"[2,1,0,1]", "[3,1,2,1]"});
    const CheckResult c = check(p, "[4, 3, 4");
    EXPECT_EQ(c.verdict, Verdict::Invalid);
    EXPECT_NE(c.message.find("expected ']' to close the bracket"), std::string::npos);
    EXPECT_EQ(c.position, 8U);
    EXPECT_DOUBLE_EQ(c.score, 0.0);
    EXPECT_FALSE(c.mistake.has_value());
    EXPECT_TRUE(c.components.empty());
    const CheckResult shape = check(p, "(4, 3, 4)");
    EXPECT_EQ(shape.verdict, Verdict::Invalid);
    EXPECT_NE(shape.message.find("this reads as a vector"), std::string::npos);

    // Nothing typed makes the checker throw.
    const std::string alphabet = "0123456789.,=+-*/()[]ijk \\sqrt";
    std::mt19937_64 rng(11);
    for (int n = 0; n < 1000; ++n) {
        std::string text;
        const auto length = static_cast<std::size_t>(rng() % 16);
        for (std::size_t i = 0; i < length; ++i) text += alphabet[rng() % alphabet.size()];
        EXPECT_NO_THROW((void)check(p, text)) << text;
    }
}

TEST(AnswerCheckerNotes, EveryNoteKeyIsListed) {
    const auto keys = all_note_keys();
    for (const char* note : {"negated_rotation", "negated_rotation_refused", "given_in_radians", "too_few_significant_figures",
                             "zeros_only", "mistake_no_credit"}) {
        EXPECT_NE(std::find(keys.begin(), keys.end(), note), keys.end()) << note;
    }
}

TEST(AnswerCheckerRead, TheResultSaysHowTheAnswerWasRead) {
    const Item p = item(Kind::Product, {"[2,1,0,1]", "[3,1,2,1]"});
    const CheckResult c = check(p, "4 + 7i + 4j + 3k");
    ASSERT_TRUE(c.read.has_value());
    EXPECT_EQ(c.read->shape, AnswerShape::Quaternion);
    EXPECT_EQ(c.read->numbers(), (std::vector<Number>{4, 7, 4, 3}));
    const CheckResult d = check(p, "[0.50, 3, 4, 7]");
    ASSERT_TRUE(d.read.has_value());
    const auto& digits = d.read->values[0].digits;
    ASSERT_TRUE(digits.has_value());
    EXPECT_TRUE(digits->decimal);
    EXPECT_EQ(digits->decimal_places, 2);
    // A quaternion written for a dot product is read as a quaternion, to name the mistake.
    const Item dot = item(Kind::Dot, {"[2,0,-3,1]", "[3,1,-2,1]"});
    const Quaternion prod = dot.problem.quaternions[0] * dot.problem.quaternions[1];
    const CheckResult q = check(dot, qtutor::testing::answer_text(AnswerShape::Quaternion, {prod.w, prod.x, prod.y, prod.z}));
    ASSERT_TRUE(q.read.has_value());
    EXPECT_EQ(q.read->shape, AnswerShape::Quaternion);
    // Nothing was read from what cannot be read.
    EXPECT_FALSE(check(p, "[4, 3, 4").read.has_value());
    EXPECT_FALSE(check(p, "(4, 3, 4)").read.has_value());
}
