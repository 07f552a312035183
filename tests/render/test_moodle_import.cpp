// moodle.xml as a Moodle site imports it: parsed by the port of Moodle's xmlize
// and its cloze reader (support/moodle_import), not by a lenient XML parser.
// Every gap's value and tolerance against a fresh solve, the box widths
// Moodle's renderer computes, names and category paths as Moodle stores them,
// and the sign the rotation questions ask for.
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/render/sheet/moodle_xml.hpp"
#include "render/moodle_fixtures.hpp"
#include "render/sheet_fixtures.hpp"
#include "support/moodle_import.hpp"

namespace qtutor {
namespace {

namespace moodle = testing::moodle;
using testing::expected_tolerance;
using testing::make_variant;
using testing::sample_header;
using testing::write_moodle_bank;

const std::string filler = "-9.9999999999999E+99";

moodle::Element import(const std::string& xml) {
    auto root = moodle::xmlize(xml);
    if (!root) throw std::runtime_error("xmlize: not well-formed");
    return *root;
}

std::vector<const moodle::Element*> questions(const moodle::Element& quiz) {
    std::vector<const moodle::Element*> out;
    for (const auto* q : quiz.all("question")) {
        if (q->attribute("type") != "category") out.push_back(q);
    }
    return out;
}

// The sign the rotation questions state, worked out here: w ≥ 0, and when w = 0
// the first nonzero component positive.
std::vector<double> stated_sign(const std::vector<Number>& q) {
    std::vector<double> out;
    int sign = 0;
    for (const auto& c : q) {
        if (sign == 0) sign = c.sign();
        out.push_back(c.to_double());
    }
    if (sign < 0) {
        for (auto& x : out) x = -x;
    }
    return out;
}

TEST(MoodleImport, XmlizeDropsTheSpaceBetweenTwoEscapedCharactersAsTheIssueSaw) {
    // What a Moodle 4.5.6 site did with the old encoding: the port reproduces it.
    const auto e = import("<t><text>x&lt;/b&gt; &amp; Co.</text></t>");
    EXPECT_EQ(moodle::import_text(e), "x</b>& Co.");
    const auto kept = import("<t><text><![CDATA[x</b> & Co.]]></text></t>");
    EXPECT_EQ(moodle::import_text(kept), "x</b> & Co.");
    EXPECT_EQ(moodle::import_text(import("<t><text>0</text></t>")), "0");
}

TEST(MoodleImport, NamesAndCategoryPathsArriveAsWritten) {
    SheetHeader header = sample_header();
    header.title = "Tom & Jerry's \"best\" x</b> & Co. < 2 > 1 ' & \" ]]> end";
    const std::string student = "Seán O'Brien & \"Co.\" < > &amp; ' \" x</b> & y";
    const auto variant = make_variant(Difficulty::Easy, 3, 1, Student{"s & 1", student}, {"norm", "product"});
    const auto quiz = import(write_moodle_bank(header, {variant}));
    const auto qs = questions(quiz);
    ASSERT_EQ(qs.size(), variant.items.size());
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const SectionSpec& s = section(item_section(variant.items[i].exercise));
        EXPECT_EQ(moodle::import_text(*qs[i]->child("name")),
                  "s & 1 " + student + ": " + s.chapter + " " + variant.items[i].exercise.id);
    }
    std::size_t categories = 0;
    for (const auto* q : quiz.all("question")) {
        if (q->attribute("type") != "category") continue;
        ++categories;
        const std::string path = moodle::import_text(*q->child("category"));
        // Moodle's path syntax doubles a '/' inside a name.
        std::string title;
        for (const char c : header.title) title += c == '/' ? std::string("//") : std::string(1, c);
        EXPECT_EQ(path.rfind("$course$/top/" + title + "/", 0), 0u) << path;
    }
    EXPECT_EQ(categories, 2u);
}

TEST(MoodleImport, EveryGapHoldsTheKeysValueAndToleranceAndEveryBoxHasOneWidth) {
    std::size_t gaps = 0;
    std::set<int> widths;
    std::set<int> widths_without_filler;
    for (const Difficulty difficulty : {Difficulty::Easy, Difficulty::Medium, Difficulty::Hard}) {
        const std::vector<SheetVariant> variants{make_variant(difficulty, 21, 3, Student{"s01", "Ana"}),
                                                 make_variant(difficulty, 22, 3, Student{"s02", "Wei"})};
        const auto quiz = import(write_moodle_bank(sample_header(), variants));
        const auto qs = questions(quiz);
        std::size_t i = 0;
        for (const auto& v : variants) {
            for (const auto& item : v.items) {
                const auto* q = qs.at(i++);
                const Solution solution = solve(item.exercise.problem);
                const auto& values = solution.answer.values;
                if (values.size() == 1) continue; // a numerical question, checked in test_moodle_xml.cpp
                const std::string name = moodle::import_text(*q->child("name"));
                ASSERT_EQ(q->attribute("type"), "cloze") << name;
                const auto cloze = moodle::extract_cloze(moodle::import_text(*q->child("questiontext")));
                ASSERT_EQ(cloze.size(), values.size()) << name;
                const CheckPolicy policy = answer_key_policy(solution);
                const bool rotation = policy.accept_negated && solution.answer.shape == AnswerShape::Quaternion;
                std::vector<double> expected;
                for (const auto& x : values) expected.push_back(x.to_double());
                if (rotation) expected = stated_sign(values);
                for (std::size_t k = 0; k < cloze.size(); ++k) {
                    ++gaps;
                    const auto& gap = cloze[k];
                    ASSERT_TRUE(gap.numerical) << name;
                    ASSERT_EQ(gap.alternatives.size(), 2u) << name;
                    const auto& right = gap.alternatives[0];
                    EXPECT_EQ(right.fraction, 1.0);
                    ASSERT_TRUE(right.tolerance) << name;
                    const double value = std::stod(moodle::stored_numerical_answer(right.answer));
                    const double tolerance = std::stod(*right.tolerance);
                    EXPECT_NEAR(value, expected[k], 1e-9 * std::max(1.0, std::fabs(expected[k]))) << name << " " << k;
                    EXPECT_NEAR(tolerance, expected_tolerance(solution), 1e-12) << name << " " << k;
                    // The filler: 0%, as written and as stored, never inside the right answer's interval.
                    const auto& dummy = gap.alternatives[1];
                    EXPECT_EQ(dummy.fraction, 0.0);
                    EXPECT_EQ(dummy.answer, filler);
                    EXPECT_EQ(moodle::stored_numerical_answer(dummy.answer), filler);
                    EXPECT_GT(std::fabs(std::stod(filler) - value), 1e98 + tolerance);
                    EXPECT_EQ(moodle::numerical_fraction(gap, value), 1.0);
                    EXPECT_EQ(moodle::numerical_fraction(gap, value + 0.9 * tolerance), 1.0);
                    EXPECT_EQ(moodle::numerical_fraction(gap, std::stod(filler)), 0.0);
                    widths.insert(moodle::box_size(gap));
                    moodle::Gap alone = gap;
                    alone.alternatives.pop_back();
                    widths_without_filler.insert(moodle::box_size(alone));
                }
            }
        }
    }
    EXPECT_GT(gaps, 100u);
    // One width for every gap of every question type: the box tells nothing.
    EXPECT_EQ(widths, std::set<int>{20});
    // Without the filler the widths would give answers away (the issue's 4, 4, 4, 1).
    EXPECT_GT(widths_without_filler.size(), 2u);
}

// The mark Moodle stores for each question is the exercise's points in the key
// (each kind's own, and the teacher's --points), and each box's share of it is
// the checker's weight of its component, so Moodle's score is the checker's.
TEST(MoodleImport, EachQuestionsMarkIsTheKeysPoints) {
    std::set<int> marks;
    for (const Difficulty difficulty : {Difficulty::Easy, Difficulty::Hard}) {
        std::vector<SheetVariant> variants{make_variant(difficulty, 31, 2, Student{"s01", "Ana"})};
        // A teacher's points: three times each kind's own.
        SheetVariant tripled = make_variant(difficulty, 32, 1, Student{"s02", "Wei"});
        for (SolvedExercise& item : tripled.items) item.points *= 3;
        variants.push_back(std::move(tripled));
        std::ostringstream key_text;
        AnswerKeyWriter key(key_text, SheetInfo{sample_header(), 31, std::string(difficulty_name(difficulty)), {"all"}, 2, {}});
        for (const SheetVariant& v : variants) key.add(v);
        key.finish();
        const nlohmann::json key_json = nlohmann::json::parse(key_text.str());
        const auto quiz = import(write_moodle_bank(sample_header(), variants));
        const auto qs = questions(quiz);
        std::size_t i = 0;
        for (std::size_t v = 0; v < variants.size(); ++v) {
            for (const nlohmann::json& item : key_json.at("variants")[v].at("items")) {
                const moodle::Element& q = *qs.at(i++);
                const std::string name = moodle::import_text(*q.child("name"));
                const int points = item.at("points").get<int>();
                EXPECT_EQ(moodle::question_default_mark(q), points) << name;
                marks.insert(points);
                if (q.attribute("type") != "cloze") continue;
                const AnswerShape shape = kind_info(*kind_from_name(item.at("kind").get<std::string>())).answer;
                const auto gaps = moodle::extract_cloze(moodle::import_text(*q.child("questiontext")));
                ASSERT_EQ(gaps.size(), answer_value_count(shape)) << name;
                for (std::size_t k = 0; k < gaps.size(); ++k) {
                    const double weight = shape == AnswerShape::Parts ? (k == 0 ? 0.5 : 1.0 / 6) : 1.0 / static_cast<double>(gaps.size());
                    EXPECT_DOUBLE_EQ(std::stod(gaps[k].defaultmark), weight * points) << name << " box " << k;
                }
            }
        }
        EXPECT_EQ(i, qs.size());
    }
    // Not one number for all: a norm is worth less than a rotated vector.
    EXPECT_GT(marks.size(), 4u);
}

TEST(MoodleImport, TheFillerIsTheLongestTextMoodleCanStore) {
    // PHP's string of a float (precision 14) is at most 20 characters below 1e100,
    // so no right answer's box is wider than the filler's.
    EXPECT_EQ(moodle::php_float_string(-1.2345678901234e18), "-1.2345678901234E+18");
    EXPECT_EQ(moodle::php_float_string(0.70710678118700), "0.707106781187");
    EXPECT_EQ(moodle::php_float_string(1e-5), "1.0E-5");
    EXPECT_EQ(moodle::php_float_string(0.0001), "0.0001");
    EXPECT_EQ(moodle::php_float_string(-14), "-14");
    EXPECT_EQ(moodle::php_float_string(1e14), "1.0E+14");
    EXPECT_EQ(moodle::php_float_string(99999999999999.0), "99999999999999");
    EXPECT_EQ(moodle::php_float_string(-0.000123456789012), "-0.000123456789012");
    for (const double x : {-0.00012345678901234567, -1.234567890123456e-99, -123456789012345678.0, 65.905157447889,
                           -1.0 / 3, 2.0 / 3 * 1e13}) {
        EXPECT_LE(moodle::php_float_string(x).size(), filler.size()) << x;
        EXPECT_LE(moodle::stored_numerical_answer(moodle_number(x)).size(), filler.size()) << x;
    }
}

TEST(MoodleImport, RotationQuestionsAskForTheStatedSignWhichTheCheckerAccepts) {
    std::size_t rotations = 0;
    std::size_t negated = 0;
    for (const Difficulty difficulty : {Difficulty::Easy, Difficulty::Medium, Difficulty::Hard}) {
        for (std::uint64_t seed = 1; seed <= 12; ++seed) {
            const auto variant = make_variant(difficulty, seed, 3, std::nullopt, {"rotation", "exp"});
            const auto quiz = import(write_moodle_bank(sample_header(), {variant}));
            const auto qs = questions(quiz);
            ASSERT_EQ(qs.size(), variant.items.size());
            for (std::size_t i = 0; i < qs.size(); ++i) {
                const Solution solution = solve(variant.items[i].exercise.problem);
                const CheckPolicy policy = answer_key_policy(solution);
                if (!(policy.accept_negated && solution.answer.shape == AnswerShape::Quaternion)) continue;
                ++rotations;
                const std::string text = moodle::import_text(*qs[i]->child("questiontext"));
                EXPECT_NE(text.find("give the one with \\(w \\ge 0\\) (when \\(w = 0\\), the one whose first nonzero "
                                    "component is positive)"),
                          std::string::npos)
                    << text;
                const auto cloze = moodle::extract_cloze(text);
                ASSERT_EQ(cloze.size(), 4u);
                std::vector<double> asked;
                for (const auto& gap : cloze) asked.push_back(std::stod(gap.alternatives[0].answer));
                const std::vector<double> stated = stated_sign(solution.answer.values);
                std::vector<double> chapter;
                for (const auto& c : solution.answer.values) chapter.push_back(c.to_double());
                const bool flipped = stated != chapter;
                EXPECT_EQ(asked.size(), stated.size());
                for (std::size_t k = 0; k < asked.size(); ++k) EXPECT_NEAR(asked[k], stated[k], 1e-9);
                negated += flipped ? 1 : 0;
                auto as_text = [](const std::vector<double>& q) {
                    return fmt::format("[{:.12g}, {:.12g}, {:.12g}, {:.12g}]", q[0], q[1], q[2], q[3]);
                };
                // The asked sign is correct for `qtutor check`, and so is the other one.
                const auto a = check_answer(solution.problem, solution.answer, as_text(asked), policy);
                EXPECT_EQ(a.verdict, Verdict::Correct) << as_text(asked);
                std::vector<double> other = asked;
                for (auto& x : other) x = -x;
                const auto b = check_answer(solution.problem, solution.answer, as_text(other), policy);
                EXPECT_EQ(b.verdict, Verdict::Correct) << as_text(other);
                // In Moodle the asked sign gets every gap; the other sign no gap but a zero one,
                // as each gap is graded alone (the question text says which sign to give).
                for (std::size_t k = 0; k < 4; ++k) {
                    EXPECT_EQ(moodle::numerical_fraction(cloze[k], asked[k]), 1.0);
                    const double t = std::stod(*cloze[k].alternatives[0].tolerance);
                    if (std::fabs(asked[k]) > t) {
                        EXPECT_EQ(moodle::numerical_fraction(cloze[k], other[k]), 0.0);
                    }
                }
            }
        }
    }
    EXPECT_GT(rotations, 20u);
    EXPECT_GT(negated, 0u) << "no rotation whose chapter q has w < 0 was drawn: the convention is never exercised";
}

} // namespace
} // namespace qtutor
