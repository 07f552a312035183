// Fair checking, tried as a student with a calculator answers: every answer of
// generated sheets of every difficulty and kind, written in decimals from the
// key's own values, checked under the key's policy (answer_key_policy).
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/render/key/answer_key_json.hpp"
#include "render/sheet_fixtures.hpp"

namespace qtutor {
namespace {

using testing::make_variant;

// The exercises of a few sheets of each difficulty, every section.
std::vector<SolvedExercise> sheet_items() {
    std::vector<SolvedExercise> items;
    for (const Difficulty d : all_difficulties) {
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            for (auto& item : make_variant(d, seed, 2).items) items.push_back(std::move(item));
        }
    }
    return items;
}

const std::vector<SolvedExercise>& items() {
    static const std::vector<SolvedExercise> all = sheet_items();
    return all;
}

// The values as a student writes the answer's shape.
std::string written(AnswerShape shape, const std::vector<std::string>& v) {
    switch (shape) {
    case AnswerShape::Scalar:
    case AnswerShape::Angle: return v.at(0);
    case AnswerShape::Quaternion: return fmt::format("[{}, {}, {}, {}]", v[0], v[1], v[2], v[3]);
    case AnswerShape::Vector: return fmt::format("({}, {}, {})", v[0], v[1], v[2]);
    case AnswerShape::Matrix:
        return fmt::format("[[{}, {}, {}], [{}, {}, {}], [{}, {}, {}]]", v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
    case AnswerShape::Parts: return fmt::format("{}, ({}, {}, {})", v[0], v[1], v[2], v[3]);
    case AnswerShape::AxisAngle: return fmt::format("({}, {}, {}), {}", v[0], v[1], v[2], v[3]);
    }
    return {};
}

std::vector<double> doubles(const Answer& a) {
    std::vector<double> out;
    for (const auto& n : a.values) out.push_back(n.to_double());
    return out;
}

// The answer's size: its largest |component|.
double size_of(const std::vector<double>& v) {
    double s = 0;
    for (const double x : v) s = std::max(s, std::fabs(x));
    return s;
}

// Each value to `places` decimal places.
std::string to_places(AnswerShape shape, const std::vector<double>& v, int places) {
    std::vector<std::string> out;
    for (const double x : v) out.push_back(fmt::format("{:.{}f}", x, places));
    return written(shape, out);
}

std::string what(const SolvedExercise& item, const std::string& text) {
    return item.exercise.id + " (" + std::string(kind_info(item.solution.problem.kind).name) + "): " + text;
}

CheckResult check(const SolvedExercise& item, const std::string& text) {
    return check_answer(item.solution, text, answer_key_policy(item.solution));
}

TEST(FairCheck, TheKeysFourDecimalsAreCorrect) {
    for (const auto& item : items()) {
        const std::string text = to_places(item.solution.answer.shape, doubles(item.solution.answer), 4);
        EXPECT_EQ(check(item, text).verdict, Verdict::Correct) << what(item, text);
    }
}

TEST(FairCheck, ThreeSignificantFiguresOfTheLargestComponentAreCorrect) {
    for (const auto& item : items()) {
        const AnswerShape shape = item.solution.answer.shape;
        if (shape == AnswerShape::Angle) continue;
        const std::vector<double> v = doubles(item.solution.answer);
        const double size = size_of(v);
        if (size == 0) continue;
        // The places of the 3rd significant figure of the largest component, for every component.
        const int places = std::max(0, 2 - static_cast<int>(std::floor(std::log10(size))));
        const std::string text = to_places(shape, v, places);
        EXPECT_EQ(check(item, text).verdict, Verdict::Correct) << what(item, text);
    }
}

TEST(FairCheck, AnglesToATenthOfADegreeAreCorrectAndThreeTenthsOffAreNot) {
    int angles = 0;
    for (const auto& item : items()) {
        if (item.solution.answer.shape != AnswerShape::Angle) continue;
        ++angles;
        const double degrees = item.solution.answer.values.at(0).to_double();
        const std::string tenth = fmt::format("{:.1f}", degrees);
        EXPECT_EQ(check(item, tenth).verdict, Verdict::Correct) << what(item, tenth);
        for (const double off : {0.3, -0.3}) {
            const std::string text = fmt::format("{:.2f}", degrees + off);
            EXPECT_NE(check(item, text).verdict, Verdict::Correct) << what(item, text);
        }
    }
    EXPECT_GT(angles, 3);
}

TEST(FairCheck, ThreePercentOfTheAnswersSizeOffIsNotCorrect) {
    for (const auto& item : items()) {
        const AnswerShape shape = item.solution.answer.shape;
        if (shape == AnswerShape::Angle) continue;
        std::vector<double> v = doubles(item.solution.answer);
        const double size = size_of(v);
        if (size == 0) continue;
        // Off in one component, the largest.
        const auto largest = std::max_element(v.begin(), v.end(), [](double a, double b) { return std::fabs(a) < std::fabs(b); });
        *largest += 0.03 * size;
        const std::string text = to_places(shape, v, 6);
        EXPECT_NE(check(item, text).verdict, Verdict::Correct) << what(item, text);
    }
}

TEST(FairCheck, AnAnswerWhoseNonzeroComponentsAreAllWrongScoresNothing) {
    int with_zeros = 0;
    for (const auto& item : items()) {
        std::vector<double> v = doubles(item.solution.answer);
        const double size = size_of(v);
        if (size == 0) continue;
        for (double& x : v) {
            if (x != 0) x += size; // wrong by the whole size; zeros stay zeros
        }
        if (std::count(v.begin(), v.end(), 0.0) > 0) ++with_zeros;
        const std::string text = to_places(item.solution.answer.shape, v, 6);
        const CheckResult r = check(item, text);
        EXPECT_EQ(r.verdict, Verdict::Incorrect) << what(item, text);
        EXPECT_EQ(r.score, 0.0) << what(item, text);
    }
    EXPECT_GT(with_zeros, 10); // the zeros that used to earn credit
}

TEST(FairCheck, TheUnrotatedIntegerVectorGetsNoRoundingNote) {
    int rotations = 0;
    for (const auto& item : items()) {
        const Problem& p = item.solution.problem;
        if (p.kind != Kind::Rotate || !p.vector) continue;
        const auto components = p.vector->components();
        std::vector<std::string> given;
        for (const auto& c : components) {
            if (!c.is_exact() || !c.exact().is_rational() || !c.exact().rational().is_integer()) break;
            given.push_back(fmt::format("{}", std::llround(c.to_double())));
        }
        if (given.size() != 3 || item.solution.answer.values == std::vector<Number>(components.begin(), components.end())) {
            continue;
        }
        ++rotations;
        const std::string text = written(AnswerShape::Vector, given);
        const CheckResult r = check(item, text);
        EXPECT_NE(r.verdict, Verdict::Correct) << what(item, text);
        EXPECT_TRUE(std::find(r.notes.begin(), r.notes.end(), "too_few_significant_figures") == r.notes.end())
            << what(item, text);
    }
    EXPECT_GT(rotations, 2);
}

// ---- the forms students write (issue 15, deliverable 3) ----

// The values with decimal commas and ';' between the components (MATLAB rows for a matrix).
std::string with_decimal_commas(AnswerShape shape, const std::vector<double>& values, int places) {
    std::vector<std::string> v;
    for (const double x : values) {
        std::string text = fmt::format("{:.{}f}", x, places);
        std::replace(text.begin(), text.end(), '.', ',');
        v.push_back(text);
    }
    switch (shape) {
    case AnswerShape::Quaternion: return fmt::format("[{}; {}; {}; {}]", v[0], v[1], v[2], v[3]);
    case AnswerShape::Vector: return fmt::format("({}; {}; {})", v[0], v[1], v[2]);
    case AnswerShape::Matrix:
        return fmt::format("[{} {} {}; {} {} {}; {} {} {}]", v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
    case AnswerShape::Parts: return fmt::format("[{}; ({}; {}; {})]", v[0], v[1], v[2], v[3]);
    // The axis with decimal commas; "and" parts it from the angle, written with its point.
    case AnswerShape::AxisAngle: return fmt::format("({}; {}; {}) and {:.{}f}", v[0], v[1], v[2], values[3], places);
    case AnswerShape::Scalar:
    case AnswerShape::Angle: break;
    }
    return {};
}

TEST(FairCheck, DecimalCommasOfTheKeysDecimalsAreCorrect) {
    int lists = 0;
    for (const auto& item : items()) {
        const AnswerShape shape = item.solution.answer.shape;
        if (shape == AnswerShape::Scalar || shape == AnswerShape::Angle) continue;
        ++lists;
        const std::string text = with_decimal_commas(shape, doubles(item.solution.answer), 4);
        const CheckResult r = check(item, text);
        EXPECT_EQ(r.verdict, Verdict::Correct) << what(item, text) << " " << r.message;
    }
    EXPECT_GT(lists, 20);
}

// A number of the exercise as a student types it.
std::string typed(const Number& n) { return fmt::format("{:.12g}", n.to_double()); }

// The rotation's axis and angle: x/sqrt(x^2 + y^2 + z^2) for each component, and θ.
struct AxisAngleText {
    std::vector<std::string> axis;
    std::string length;
    std::string theta;
};

std::optional<AxisAngleText> axis_angle_text(const Problem& p) {
    if (!p.axis || !p.angle) return std::nullopt;
    AxisAngleText t;
    for (const auto& c : p.axis->components()) t.axis.push_back("(" + typed(c) + ")");
    t.length = fmt::format("sqrt({}^2 + {}^2 + {}^2)", t.axis[0], t.axis[1], t.axis[2]);
    t.theta = typed(p.angle->degrees);
    return t;
}

// The rotation and exp exercises, with their axis and angle as typed.
std::vector<std::pair<const SolvedExercise*, AxisAngleText>> axis_angle_items() {
    std::vector<std::pair<const SolvedExercise*, AxisAngleText>> out;
    for (const auto& item : items()) {
        const Problem& p = item.solution.problem;
        if (p.kind != Kind::Rotation && p.kind != Kind::Exp) continue;
        if (auto t = axis_angle_text(p)) out.emplace_back(&item, std::move(*t));
    }
    return out;
}

TEST(FairCheck, TheRotationQuaternionWrittenWithCosAndSinIsCorrect) {
    const auto rotations = axis_angle_items();
    for (const auto& [exercise, text_of] : rotations) {
        const SolvedExercise& item = *exercise;
        const AxisAngleText* t = &text_of;
        // [cos(θ/2°), sin(θ/2°)·x/|v|, sin(θ/2°)·y/|v|, sin(θ/2°)·z/|v|]
        std::string text = fmt::format("[cos({}/2°)", t->theta);
        for (const auto& c : t->axis) text += fmt::format(", sin({}/2°)·{}/{}", t->theta, c, t->length);
        text += "]";
        const CheckResult r = check(item, text);
        EXPECT_EQ(r.verdict, Verdict::Correct) << what(item, text) << " " << r.message;
        EXPECT_TRUE(r.notes.empty()) << what(item, text);
    }
    EXPECT_GT(rotations.size(), 5U);
}

TEST(FairCheck, TheExponentialFormFromTheAxisAndAngleIsCorrect) {
    const auto exps = axis_angle_items();
    int exact = 0;
    for (const auto& [exercise, text_of] : exps) {
        const SolvedExercise& item = *exercise;
        const AxisAngleText* t = &text_of;
        // e^((θ/2 in radians)·v̂) = e^((θ π/360)(x i + y j + z k)/|v|)
        const std::string text = fmt::format("e^(({} pi/360)({} i + {} j + {} k)/{})", t->theta, t->axis[0], t->axis[1],
                                             t->axis[2], t->length);
        const CheckResult r = check(item, text);
        EXPECT_EQ(r.verdict, Verdict::Correct) << what(item, text) << " " << r.message;
        ASSERT_TRUE(r.read.has_value()) << what(item, text);
        const auto& read = r.read->values;
        if (std::all_of(read.begin(), read.end(), [](const AnswerValue& v) { return v.value.is_exact(); })) {
            ++exact;
            EXPECT_EQ(r.read->numbers(), item.solution.answer.values) << what(item, text);
        }
        // exp(...) reads the same.
        const std::string exp_text = "exp" + text.substr(2);
        EXPECT_EQ(check(item, exp_text).verdict, Verdict::Correct) << what(item, exp_text);
    }
    EXPECT_GT(exps.size(), 5U);
    EXPECT_GT(exact, 0); // the special angles read exactly
}

TEST(FairCheck, TheRotatedVectorAsAPureQuaternionIsCorrectWithANote) {
    int rotations = 0;
    for (const auto& item : items()) {
        if (item.solution.problem.kind != Kind::Rotate) continue;
        ++rotations;
        const std::vector<double> v = doubles(item.solution.answer);
        const std::string text = fmt::format("[0, {:.4f}, {:.4f}, {:.4f}]", v[0], v[1], v[2]);
        const CheckResult r = check(item, text);
        EXPECT_EQ(r.verdict, Verdict::Correct) << what(item, text);
        EXPECT_TRUE(std::find(r.notes.begin(), r.notes.end(), "vector_as_pure_quaternion") != r.notes.end())
            << what(item, text);
    }
    EXPECT_GT(rotations, 2);
}

} // namespace
} // namespace qtutor
