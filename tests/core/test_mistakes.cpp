// The common mistakes: their values on the chapter's examples, and on many
// generated and random exercises each mistaken answer, written as a student would
// write it, is recognized and named, while the right answer is correct and names none.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/check/mistakes.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "support/answer_text.hpp"
#include "support/random_inputs.hpp"

using namespace qtutor;

namespace {

Number root(std::int64_t n, Rational c = 1) { return Number(Exact::sqrt_of(n, c)); }
Number frac(std::int64_t a, std::int64_t b) { return Rational(a, b); }

std::vector<Mistake> mistakes_of(Kind kind, const std::vector<std::string>& operands) {
    return common_mistakes(read_problem(kind, operands));
}

const Mistake* find(const std::vector<Mistake>& mistakes, std::string_view key, AnswerShape shape) {
    for (const auto& m : mistakes) {
        if (m.key == key && m.shape == shape) return &m;
    }
    return nullptr;
}

// Succeeds when the mistake is there with these values (exact ones exactly, others to 1e-6).
::testing::AssertionResult gives(const std::vector<Mistake>& mistakes, std::string_view key, AnswerShape shape,
                               const std::vector<Number>& values) {
    const Mistake* m = find(mistakes, key, shape);
    if (m == nullptr) return ::testing::AssertionFailure() << key << " is missing";
    if (m->values.size() != values.size()) return ::testing::AssertionFailure() << key << ": " << m->values.size() << " values";
    for (std::size_t i = 0; i < values.size(); ++i) {
        const bool same = values[i].is_exact() ? (m->values[i].is_exact() && m->values[i] == values[i])
                                               : std::fabs(m->values[i].to_double() - values[i].to_double()) < 1e-6;
        if (!same) {
            return ::testing::AssertionFailure() << key << ": value " << i << " is " << m->values[i].to_double()
                                               << ", expected " << values[i].to_double();
        }
    }
    return ::testing::AssertionSuccess();
}

bool has(const std::vector<Mistake>& mistakes, std::string_view key) {
    return std::any_of(mistakes.begin(), mistakes.end(), [&](const Mistake& m) { return m.key == key; });
}

Number approx(double x) { return Number::approximate(x); }

const auto Q = AnswerShape::Quaternion;

} // namespace

// ---- the values of each mistake, on the chapter's examples ----

TEST(MistakeValues, ProductOfExamples5c1And5c2) {
    const auto m = mistakes_of(Kind::Product, {"[2,1,0,1]", "[3,1,2,1]"}); // [4, 3, 4, 7]
    EXPECT_TRUE(gives(m, "product.order", Q, {4, 7, 4, 3}));
    EXPECT_TRUE(gives(m, "product.no_cross", Q, {4, 5, 4, 5}));
    EXPECT_TRUE(gives(m, "product.dot_plus", Q, {8, 3, 4, 7}));
    EXPECT_TRUE(gives(m, "product.componentwise", Q, {6, 1, 0, 1}));
    // v₁ × v₂ = (−2, 0, 2): a wrong sign on its j component changes nothing, so it is left out.
    EXPECT_FALSE(has(m, "product.j_cofactor_sign"));
    const auto m2 = mistakes_of(Kind::Product, {"[5,1,1,3]", "[2,2,0,1]"}); // [5, 13, 7, 9]
    EXPECT_TRUE(gives(m2, "product.j_cofactor_sign", Q, {5, 13, -3, 9}));
    EXPECT_TRUE(gives(m2, "product.order", Q, {5, 11, -3, 13}));
}

TEST(MistakeValues, NormLengthNormalizeConjugateInverse) {
    const auto norm = mistakes_of(Kind::Norm, {"[1,0,2,-3]"});
    EXPECT_TRUE(gives(norm, "norm.is_length", AnswerShape::Scalar, {root(14)}));
    EXPECT_TRUE(gives(norm, "norm.negative_squares", AnswerShape::Scalar, {-4}));
    const auto len = mistakes_of(Kind::Length, {"[1,0,1,-1]"});
    EXPECT_TRUE(gives(len, "length.is_norm", AnswerShape::Scalar, {3}));
    EXPECT_TRUE(gives(len, "length.negative_squares", AnswerShape::Scalar, {1}));
    EXPECT_TRUE(gives(norm, "norm.vector_only", AnswerShape::Scalar, {13}));
    EXPECT_TRUE(gives(len, "length.vector_only", AnswerShape::Scalar, {root(2)}));
    // N = 1: the norm and the length agree, nothing to tell apart; only leaving a out does.
    const auto unit = mistakes_of(Kind::Norm, {"[1,0,0,0]"});
    ASSERT_EQ(unit.size(), 1u);
    EXPECT_TRUE(gives(unit, "norm.vector_only", AnswerShape::Scalar, {0}));

    const auto normalize = mistakes_of(Kind::Normalize, {"[1,1,2,-1]"});
    EXPECT_TRUE(gives(normalize, "normalize.divide_by_norm", Q, {frac(1, 7), frac(1, 7), frac(2, 7), frac(-1, 7)}));
    const auto conj = mistakes_of(Kind::Conjugate, {"[2,3,-5,7]"});
    EXPECT_TRUE(gives(conj, "conjugate.real_negated", Q, {-2, -3, 5, -7}));
    EXPECT_TRUE(gives(conj, "conjugate.unchanged", Q, {2, 3, -5, 7}));
    EXPECT_TRUE(gives(conj, "conjugate.real_only", Q, {-2, 3, -5, 7}));
    // a = 0: −q is q̃ and [−a, x, y, z] is q, so only q copied unchanged is left to name.
    const auto pure = mistakes_of(Kind::Conjugate, {"[0,3,-5,7]"});
    ASSERT_EQ(pure.size(), 1u);
    EXPECT_TRUE(gives(pure, "conjugate.unchanged", Q, {0, 3, -5, 7}));

    const auto inv = mistakes_of(Kind::Inverse, {"[1,2,2,1]"}); // Example 4.2, N = 10
    EXPECT_TRUE(gives(inv, "inverse.no_conjugate", Q, {frac(1, 10), frac(1, 5), frac(1, 5), frac(1, 10)}));
    EXPECT_TRUE(gives(inv, "inverse.divide_by_length", Q,
                      {root(10, Rational(1, 10)), root(10, Rational(-2, 10)), root(10, Rational(-2, 10)), root(10, Rational(-1, 10))}));
    EXPECT_TRUE(gives(inv, "inverse.real_negated", Q, {frac(-1, 10), frac(-1, 5), frac(-1, 5), frac(-1, 10)}));
    EXPECT_TRUE(gives(inv, "inverse.no_divide", Q, {1, -2, -2, -1}));
    EXPECT_TRUE(gives(inv, "inverse.unchanged", Q, {1, 2, 2, 1}));
}

TEST(MistakeValues, PartsSumsDotAndVector) {
    EXPECT_TRUE(gives(mistakes_of(Kind::Parts, {"[5,3,1,7]"}), "parts.scalar_last", AnswerShape::Parts, {7, 5, 3, 1}));
    EXPECT_TRUE(gives(mistakes_of(Kind::FromParts, {"5", "(2,6,-4)"}), "from_parts.scalar_last", Q, {2, 6, -4, 5}));
    EXPECT_TRUE(gives(mistakes_of(Kind::Vector, {"(1,3,-5)"}), "vector.zero_last", Q, {1, 3, -5, 0}));
    EXPECT_TRUE(gives(mistakes_of(Kind::Add, {"[2,1,0,-1]", "[3,1,-2,1]"}), "add.difference", Q, {-1, 0, 2, -2}));
    EXPECT_TRUE(gives(mistakes_of(Kind::Combine, {"3", "[2,1,0,-1]", "-2", "[3,1,-2,1]"}), "combine.sign_slip", Q,
                      {12, 5, -4, -1}));
    const auto dot = mistakes_of(Kind::Dot, {"[2,0,-3,1]", "[3,1,-2,1]"}); // q₃ • q₂ = 13
    EXPECT_TRUE(gives(dot, "dot.as_product", AnswerShape::Scalar, {-1}));
    EXPECT_TRUE(gives(dot, "dot.as_product", Q, {-1, 1, -12, 8}));
    EXPECT_TRUE(gives(dot, "dot.vector_only", AnswerShape::Scalar, {7}));
}

TEST(MistakeValues, RotationAndExponential) {
    // 120° about (1, 2, 2): q = [1/2, √3/6, √3/3, √3/3].
    const Number r3 = root(3);
    for (const Kind kind : {Kind::Rotation, Kind::Exp}) {
        const auto m = mistakes_of(kind, {"(1,2,2)", "120"});
        EXPECT_TRUE(gives(m, "rotation.full_angle", Q, {frac(-1, 2), r3 / Number(6), r3 / Number(3), r3 / Number(3)}));
        EXPECT_TRUE(gives(m, "rotation.axis_not_normalized", Q, {frac(1, 2), r3 / Number(2), r3, r3}));
        EXPECT_TRUE(gives(m, "rotation.sin_cos_swapped", Q, {r3 / Number(2), frac(1, 6), frac(1, 3), frac(1, 3)}));
        const double c = std::cos(60.0);
        const double s = std::sin(60.0);
        EXPECT_TRUE(gives(m, "rotation.degrees_as_radians", Q, {approx(c), approx(s / 3), approx(2 * s / 3), approx(2 * s / 3)}));
        // The exponential form without sin(θ/2): [cos 60°, v̂].
        EXPECT_EQ(has(m, "exp.no_sin"), kind == Kind::Exp);
        if (kind == Kind::Exp) {
            EXPECT_TRUE(gives(m, "exp.no_sin", Q, {frac(1, 2), frac(1, 3), frac(2, 3), frac(2, 3)}));
        }
    }
    // Example 6.3, 180° about (1, 2, 2): θ gives [−1, 0, 0, 0] and swapping sin and cos
    // [1, 0, 0, 0], the same rotation, so only the first is named.
    const auto half_turn = mistakes_of(Kind::Rotation, {"(1,2,2)", "180"});
    EXPECT_TRUE(gives(half_turn, "rotation.full_angle", Q, {-1, 0, 0, 0}));
    EXPECT_TRUE(gives(half_turn, "rotation.axis_not_normalized", Q, {0, 1, 2, 2}));
    EXPECT_FALSE(has(half_turn, "rotation.sin_cos_swapped"));
    // Example 6.1 (axis (1, 0, 1), 90°): sin 45° = cos 45°, so swapping them is no mistake.
    EXPECT_FALSE(has(mistakes_of(Kind::Rotation, {"(1,0,1)", "90"}), "rotation.sin_cos_swapped"));
    // A unit axis cannot be left unnormalized.
    EXPECT_FALSE(has(mistakes_of(Kind::Rotation, {"(0,0,1)", "60"}), "rotation.axis_not_normalized"));
}

TEST(MistakeValues, AngleBetweenQuaternions) {
    const auto m = mistakes_of(Kind::Angle, {"[2/sqrt(6), 1/sqrt(6), 0, -1/sqrt(6)]", "[1/2, 1/2, -1/2, 1/2]"});
    EXPECT_TRUE(gives(m, "angle.no_acos", AnswerShape::Angle, {root(6, Rational(1, 6))}));
    EXPECT_TRUE(gives(m, "angle.radians", AnswerShape::Angle, {approx(std::acos(1 / std::sqrt(6.0)))}));
    EXPECT_FALSE(has(m, "angle.not_normalized")); // unit inputs
    // Inputs that are not unit: acos of their plain dot product, when it is in [−1, 1].
    const auto n = mistakes_of(Kind::Angle, {"[1,1,0,0]", "[1,0,0,0]"}); // 45°
    EXPECT_TRUE(gives(n, "angle.no_acos", AnswerShape::Angle, {root(2, Rational(1, 2))}));
    EXPECT_TRUE(gives(n, "angle.not_normalized", AnswerShape::Angle, {0}));
    EXPECT_TRUE(gives(n, "angle.doubled", AnswerShape::Angle, {90}));
    EXPECT_TRUE(gives(n, "angle.supplement", AnswerShape::Angle, {135})); // the angle with −q₂
    EXPECT_FALSE(has(mistakes_of(Kind::Angle, {"[2,1,0,0]", "[3,0,0,1]"}), "angle.not_normalized")); // acos 6
}

TEST(MistakeValues, RotatingAVector) {
    // Section 9.b: 90° about x, u = (0, 1, 2) → (0, −2, 1).
    const auto by_q = mistakes_of(Kind::Rotate, {"[sqrt(2)/2, sqrt(2)/2, 0, 0]", "(0,1,2)"});
    EXPECT_TRUE(gives(by_q, "rotate.conjugate_first", AnswerShape::Vector, {0, 2, -1}));
    EXPECT_TRUE(gives(by_q, "rotate.no_conjugate", AnswerShape::Vector, {0, 1, 2}));
    EXPECT_FALSE(has(by_q, "rotate.not_normalized"));
    // u ⟂ the axis: q[0, u] has real part 0, a vector, so no quaternion given for one.
    EXPECT_FALSE(has(by_q, "rotate.half_product"));
    const Number r2h = root(2, Rational(1, 2));
    EXPECT_TRUE(gives(mistakes_of(Kind::Rotate, {"[1,1,0,0]", "(1,1,0)"}), "rotate.half_product", Q, {-r2h, r2h, r2h, r2h}));
    const auto by_axis = mistakes_of(Kind::Rotate, {"(1,0,0)", "90", "(0,1,2)"});
    EXPECT_TRUE(gives(by_axis, "rotate.conjugate_first", AnswerShape::Vector, {0, 2, -1}));
    EXPECT_TRUE(gives(by_axis, "rotation.full_angle", AnswerShape::Vector, {0, -1, -2}));
    // Not normalized: q = [1, 1, 0, 0] scales the image by N(q) = 2.
    const auto raw = mistakes_of(Kind::Rotate, {"[1,1,0,0]", "(0,1,2)"});
    EXPECT_TRUE(gives(raw, "rotate.not_normalized", AnswerShape::Vector, {0, -4, 2}));
}

TEST(MistakeValues, RotationMatrices) {
    const Number r3h = root(3, Rational(1, 2));
    const Number h = frac(1, 2);
    const auto m = mistakes_of(Kind::Matrix, {"[sqrt(3)/2, 0, 0, 1/2]"}); // 60° about z
    EXPECT_TRUE(gives(m, "matrix.transposed", AnswerShape::Matrix, {h, r3h, 0, -r3h, h, 0, 0, 0, 1}));
    EXPECT_FALSE(has(m, "matrix.not_normalized"));
    const auto raw = mistakes_of(Kind::Matrix, {"[1, 0, 0, 1]"}); // N = 2
    EXPECT_TRUE(gives(raw, "matrix.not_normalized", AnswerShape::Matrix, {-1, -2, 0, 2, -1, 0, 0, 0, 1}));
    EXPECT_TRUE(mistakes_of(Kind::Matrix, {"[0, 1, 0, 0]"}).empty()); // 180°: R is symmetric

    const auto rod = mistakes_of(Kind::Rodrigues, {"(0,0,1)", "60"});
    EXPECT_TRUE(gives(rod, "rodrigues.transposed", AnswerShape::Matrix, {h, r3h, 0, -r3h, h, 0, 0, 0, 1}));
    EXPECT_TRUE(gives(rod, "rodrigues.half_angle", AnswerShape::Matrix, {r3h, -h, 0, h, r3h, 0, 0, 0, 1}));
    // sin 60° = cos 30°: swapping sin and cos gives the half-angle matrix again, named once.
    EXPECT_FALSE(has(rod, "rodrigues.sin_cos_swapped"));
    const double s = std::sin(60.0);
    const double c = std::cos(60.0);
    EXPECT_TRUE(gives(rod, "rodrigues.degrees_as_radians", AnswerShape::Matrix,
                      {approx(c), approx(-s), 0, approx(s), approx(c), 0, 0, 0, 1}));
    const auto rod2 = mistakes_of(Kind::Rodrigues, {"(0,0,2)", "90"});
    EXPECT_TRUE(gives(rod2, "rodrigues.axis_not_normalized", AnswerShape::Matrix, {-3, -2, 0, 2, -3, 0, 0, 0, 1}));
    EXPECT_TRUE(gives(rod2, "rodrigues.sin_cos_swapped", AnswerShape::Matrix, {1, 0, 0, 0, 1, 0, 0, 0, 1}));
}

// ---- named on generated exercises ----

namespace {

std::vector<std::string> all_slugs() {
    std::vector<std::string> slugs;
    for (const auto& section : generator_spec().sections) slugs.push_back(section.slug);
    return slugs;
}

// How often each key was named, written exactly and in decimals.
struct Tally {
    std::map<std::string, int> exact;
    std::map<std::string, int> decimal;
    int exercises = 0;
};

bool accepted_as(const Problem& p, AnswerShape shape, const std::vector<Number>& values, const std::string& text,
                 const CheckPolicy& policy) {
    Answer a;
    a.shape = shape;
    a.values = values;
    return check_answer(p, a, text, policy).verdict == Verdict::Correct;
}

std::string describe(const Problem& p) { return std::string(kind_info(p.kind).name) + " " + canonical_key(p); }

// Checks the right answer and every common mistake of the problem, written out as text.
void check_exercise(const Problem& p, Tally& tally) {
    using qtutor::testing::answer_text;
    using qtutor::testing::QuaternionStyle;
    Answer expected;
    std::vector<Mistake> mistakes;
    try {
        expected = solve(p).answer;
        mistakes = common_mistakes(p);
    } catch (const Error&) {
        return; // a random problem the solver refuses
    }
    ++tally.exercises;
    const CheckPolicy policy = default_check_policy(p.kind);
    const QuaternionStyle style = tally.exercises % 2 == 0 ? QuaternionStyle::Units : QuaternionStyle::Brackets;
    const std::string label = describe(p);

    for (const int figures : {0, 6}) {
        const std::string text = answer_text(expected.shape, expected.values, figures, style);
        const CheckResult r = check_answer(p, expected, text, policy);
        EXPECT_EQ(r.verdict, Verdict::Correct) << label << ": right answer " << text << " " << r.message;
        EXPECT_FALSE(r.mistake.has_value()) << label << ": right answer " << text << " named " << *r.mistake;
    }

    for (std::size_t k = 0; k < mistakes.size(); ++k) {
        const Mistake& m = mistakes[k];
        const std::string text = answer_text(m.shape, m.values, 0, style);
        const CheckResult r = check_answer(p, expected, text, policy);
        EXPECT_NE(r.verdict, Verdict::Correct) << label << ": " << m.key << " " << text;
        EXPECT_NE(r.verdict, Verdict::Invalid) << label << ": " << m.key << " " << text << " " << r.message;
        EXPECT_EQ(r.mistake.value_or("(none)"), m.key) << label << ": " << text;
        if (r.mistake == m.key) ++tally.exact[m.key];

        // As decimals to 6 figures, unless those digits also fit the right answer or an earlier mistake.
        const std::string decimals = answer_text(m.shape, m.values, 6, style);
        bool ambiguous = accepted_as(p, expected.shape, expected.values, decimals, policy);
        for (std::size_t j = 0; j < k && !ambiguous; ++j) {
            ambiguous = accepted_as(p, mistakes[j].shape, mistakes[j].values, decimals, policy);
        }
        if (ambiguous) continue;
        const CheckResult d = check_answer(p, expected, decimals, policy);
        EXPECT_EQ(d.mistake.value_or("(none)"), m.key) << label << ": " << decimals;
        if (d.mistake == m.key) ++tally.decimal[m.key];
    }
}

// A random problem of the kind from RandomInputs (non-unit quaternions, any axes and angles).
Problem random_problem(Kind kind, qtutor::testing::RandomInputs& rng) {
    Problem p;
    p.kind = kind;
    switch (kind) {
    case Kind::Parts:
    case Kind::Norm:
    case Kind::Length:
    case Kind::Normalize:
    case Kind::Conjugate:
    case Kind::Inverse:
    case Kind::Matrix: p.quaternions = {rng.nonzero_quaternion()}; break;
    case Kind::Dot:
    case Kind::Add:
    case Kind::Product: p.quaternions = {rng.nonzero_quaternion(), rng.nonzero_quaternion()}; break;
    case Kind::Angle: {
        // Components −1, 0, 1: quaternions that are not unit, with dot products often in [−1, 1].
        const auto small = [&] {
            Quaternion q;
            do {
                q = {Number(rng.integer(-1, 1)), Number(rng.integer(-1, 1)), Number(rng.integer(-1, 1)), Number(rng.integer(-1, 1))};
            } while (q.is_zero());
            return q;
        };
        p.quaternions = {small(), small()};
        break;
    }
    case Kind::Combine:
        p.scalars = {Number(rng.integer(1, 5)), Number(-rng.integer(1, 5))};
        p.quaternions = {rng.quaternion(), rng.quaternion()};
        break;
    case Kind::FromParts:
        p.scalars = {rng.component()};
        p.vector = rng.vector();
        break;
    case Kind::Vector: p.vector = rng.vector(); break;
    case Kind::Rotation:
    case Kind::Exp:
    case Kind::Rodrigues:
        p.axis = rng.axis();
        p.angle = rng.angle();
        break;
    case Kind::Units: p.units = rng.signed_units(6); break;
    case Kind::Compose:
        p.axis = rng.axis();
        p.angle = rng.angle();
        p.axis2 = rng.axis();
        p.angle2 = rng.angle();
        break;
    case Kind::FromMatrix: p.matrix = rotation_matrix(rotation_quaternion(rng.axis(), rng.angle())); break;
    case Kind::AxisAngle:
        // Any q with a vector part (none: no turn, refused), unit or not, w of either sign.
        do {
            p.quaternions = {rng.nonzero_quaternion()};
        } while (p.quaternions[0].vector().is_zero());
        break;
    case Kind::Rotate:
        if (rng.integer(0, 1) == 0) {
            p.quaternions = {rng.nonzero_quaternion()};
        } else {
            p.axis = rng.axis();
            p.angle = rng.angle();
        }
        p.vector = rng.vector();
        break;
    }
    return p;
}

} // namespace

TEST(MistakeNamed, EveryMistakeOnGeneratedAndRandomExercises) {
    Tally tally;
    // Issue 15's mistakes, each named on the generated exercises of every level.
    const std::vector<std::string> every_level = {"conjugate.unchanged", "conjugate.real_only", "inverse.unchanged",
                                                  "angle.doubled", "angle.supplement", "exp.no_sin", "norm.vector_only",
                                                  "length.vector_only", "rotate.half_product",
                                                  // Issue 16's.
                                                  "units.commuted", "compose.order",
                                                  "compose.added_angles", "from_matrix.transposed",
                                                  "from_matrix.not_divided", "from_matrix.root_not_halved",
                                                  "axis_angle.no_double", "axis_angle.not_divided",
                                                  "axis_angle.radians", "axis_angle.over_half_turn"};
    for (const Difficulty d : all_difficulties) {
        const std::map<std::string, int> before = tally.exact;
        for (std::uint64_t seed = 0; seed < 4; ++seed) {
            for (const auto& e : generate_exercises(all_slugs(), 4, d, generator_spec(), 1000 + seed)) check_exercise(e.problem, tally);
        }
        for (const std::string& key : every_level) {
            const auto was = before.find(key);
            EXPECT_GE(tally.exact[key] - (was == before.end() ? 0 : was->second), 1) << key << " at " << difficulty_name(d);
        }
    }
    const int generated = tally.exercises;
    EXPECT_GE(generated, 3 * 4 * 14 * 4);
    qtutor::testing::RandomInputs rng(2024);
    for (const auto& info : all_kinds()) {
        for (int n = 0; n < 25; ++n) check_exercise(random_problem(info.kind, rng), tally);
    }
    EXPECT_GT(tally.exercises, generated + 18 * 20);
    // Every mistake was met, recognized and named, many times, written exactly and in decimals.
    for (const auto key : all_mistake_keys()) {
        if (std::getenv("QTUTOR_PRINT_TALLY") != nullptr) {
            std::printf("%-32s %5d %5d\n", std::string(key).c_str(), tally.exact[std::string(key)], tally.decimal[std::string(key)]);
        }
        EXPECT_GE(tally.exact[std::string(key)], 5) << key;
        EXPECT_GE(tally.decimal[std::string(key)], 3) << key;
    }
}

TEST(MistakeNamed, TheRequiredMistakesAreAllThere) {
    const auto keys = all_mistake_keys();
    for (const char* key : {"product.order", "product.no_cross", "product.j_cofactor_sign", "product.dot_plus",
                            "inverse.no_conjugate", "inverse.divide_by_length", "normalize.divide_by_norm",
                            "conjugate.real_negated", "inverse.real_negated", "norm.is_length", "length.is_norm",
                            "rotation.full_angle", "rotation.axis_not_normalized", "rotation.sin_cos_swapped",
                            "rotation.degrees_as_radians", "angle.no_acos", "angle.radians", "rotate.conjugate_first",
                            "rotate.no_conjugate", "matrix.transposed", "rodrigues.transposed", "dot.as_product",
                            "conjugate.unchanged", "inverse.unchanged", "angle.doubled", "angle.supplement",
                            "exp.no_sin", "rotation.full_angle", "norm.vector_only", "rotate.half_product"}) {
        EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
    }
    const std::set<std::string_view> unique(keys.begin(), keys.end());
    EXPECT_EQ(unique.size(), keys.size());
}

TEST(MistakeNamed, EveryKeyHasItsTextInContent) {
    // content/mistakes.json, read with a small scanner (core tests do not link the JSON library):
    // the keys of the top-level object, each followed by "name" and "feedback".
    const auto path = std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "content" / "mistakes.json";
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    std::set<std::string> entries;
    std::size_t at = 0;
    while ((at = text.find("\n  \"", at)) != std::string::npos) {
        const std::size_t begin = at + 4;
        const std::size_t end = text.find('"', begin);
        entries.insert(text.substr(begin, end - begin));
        const std::size_t close = text.find('}', end);
        const std::string body = text.substr(end, close - end);
        EXPECT_NE(body.find("\"name\": \""), std::string::npos) << text.substr(begin, end - begin);
        EXPECT_NE(body.find("\"feedback\": \""), std::string::npos) << text.substr(begin, end - begin);
        at = end;
    }
    std::set<std::string> keys;
    for (const auto key : all_mistake_keys()) keys.emplace(key);
    for (const auto key : all_note_keys()) keys.emplace(key);
    EXPECT_EQ(entries, keys);
}
