// What an exercise is worth: each kind's points from content/sections.json,
// and the teacher's --points over them (PointsRule).
#include <gtest/gtest.h>

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/generate/exercise_points.hpp"

namespace qtutor {
namespace {

int default_points(Kind kind) { return generator_spec().kind_points(kind); }

int points(const std::vector<std::string>& entries, Kind kind) {
    return parse_points(entries, generator_spec()).points_for(kind, default_points(kind));
}

std::string points_error(const std::vector<std::string>& entries) {
    try {
        parse_points(entries, generator_spec());
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(ExercisePoints, EachKindIsWorthItsWorkInWholePointsPerComponent) {
    for (const KindInfo& info : all_kinds()) {
        const int p = default_points(info.kind);
        EXPECT_GE(p, 1) << info.name;
        EXPECT_EQ(p % component_points_unit(info.answer), 0) << info.name;
    }
    // A conjugate is not worth a vector rotation, nor a norm a product.
    EXPECT_LT(default_points(Kind::Conjugate), default_points(Kind::Rotate));
    EXPECT_LT(default_points(Kind::Norm), default_points(Kind::Product));
    EXPECT_LT(default_points(Kind::Conjugate), default_points(Kind::Inverse));
    EXPECT_EQ(default_points(Kind::Rotate), 9);
    EXPECT_EQ(default_points(Kind::Norm), 2);
}

TEST(ExercisePoints, ComponentPointsAreTheCheckersShares) {
    EXPECT_EQ(component_points_unit(AnswerShape::Scalar), 1);
    EXPECT_EQ(component_points_unit(AnswerShape::Quaternion), 4);
    EXPECT_EQ(component_points_unit(AnswerShape::Vector), 3);
    EXPECT_EQ(component_points_unit(AnswerShape::Matrix), 9);
    EXPECT_EQ(component_points_unit(AnswerShape::Parts), 6);
    // Parts: the real part half, each vector component a sixth.
    EXPECT_EQ(component_points(AnswerShape::Parts, 0, 12), 6);
    EXPECT_EQ(component_points(AnswerShape::Parts, 3, 12), 2);
    EXPECT_EQ(component_points(AnswerShape::Quaternion, 2, 8), 2);
    EXPECT_EQ(component_points(AnswerShape::Matrix, 8, 9), 1);
}

TEST(ExercisePoints, TheTeachersPointsWinOverTheDefaults) {
    EXPECT_EQ(points({}, Kind::Product), default_points(Kind::Product));
    EXPECT_EQ(points({"3"}, Kind::Product), 3);
    EXPECT_EQ(points({"3"}, Kind::Norm), 3);
    // A kind, a section (all its kinds), a chapter number, with spaces.
    EXPECT_EQ(points({"product=12"}, Kind::Product), 12);
    EXPECT_EQ(points({"product=12"}, Kind::Norm), default_points(Kind::Norm));
    EXPECT_EQ(points({"norm=5"}, Kind::Length), 5);
    EXPECT_EQ(points({" 9.b = 18 "}, Kind::Rotate), 18);
    EXPECT_EQ(points({"10=18"}, Kind::Rodrigues), 18);
    EXPECT_EQ(points({"length=1"}, Kind::Norm), default_points(Kind::Norm));
    // A named kind wins over the number for every exercise, whatever the order;
    // a later entry wins over an earlier one for the same kind.
    EXPECT_EQ(points({"rotate=6", "2"}, Kind::Rotate), 2);
    EXPECT_EQ(points({"2", "rotate=6"}, Kind::Rotate), 6);
    EXPECT_EQ(points({"2", "rotate=6"}, Kind::Dot), 2);
    EXPECT_EQ(points({"rotate=6", "rotate=3"}, Kind::Rotate), 3);
}

TEST(ExercisePoints, BadEntriesAreNamed) {
    EXPECT_EQ(points_error({"x"}), "--points: 'x' is not a number of points, KIND=N or SECTION=N");
    EXPECT_EQ(points_error({"product="}), "--points: 'product=' is not a number of points, KIND=N or SECTION=N");
    EXPECT_EQ(points_error({"0"}), "--points: 0 in '0' is outside 1 to 100");
    EXPECT_EQ(points_error({"product=101"}), "--points: 101 in 'product=101' is outside 1 to 100");
    EXPECT_EQ(points_error({"=3"}), "--points: '=3' names no kind or section (write N alone for every exercise)");
    EXPECT_EQ(points_error({"nrom=3"}).rfind("--points: unknown section 'nrom'; valid: ", 0), 0u);
    EXPECT_EQ(points_error({"2.5"}), "--points: '2.5' is not a number of points, KIND=N or SECTION=N");
}

TEST(ExercisePoints, TheMoodleBankNeedsWholePointsForEachBox) {
    const GeneratorSpec& spec = generator_spec();
    const auto all = uniform_plan(resolve_sections({"all"}, spec), 2, Difficulty::Medium);
    EXPECT_EQ(unsplittable_points(parse_points({}, spec), all, spec), std::nullopt);
    EXPECT_EQ(unsplittable_points(parse_points({"36"}, spec), all, spec), std::nullopt);
    // 1 point for every exercise: the first kind that cannot split it is parts (6 shares).
    EXPECT_EQ(unsplittable_points(parse_points({"1"}, spec), all, spec), (std::pair{Kind::Parts, 1}));
    EXPECT_EQ(unsplittable_points(parse_points({"1"}, spec), uniform_plan(resolve_sections({"norm", "dot"}, spec), 2, Difficulty::Medium), spec),
              std::nullopt);
    EXPECT_EQ(unsplittable_points(parse_points({"product=6"}, spec), all, spec), (std::pair{Kind::Product, 6}));
}

} // namespace
} // namespace qtutor
