// The practice session as data: the plan drawn from the seed, what the student
// does at each exercise, the adaptive rule that brings a kind back, the summary.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/check/mistakes.hpp"
#include "qtutor/core/practice/practice_session.hpp"
#include "support/answer_text.hpp"

namespace qtutor {
namespace {

PracticeOptions options(std::vector<std::string> sections, int count, std::uint64_t seed) {
    PracticeOptions o;
    o.sections = std::move(sections);
    o.count = count;
    o.seed = seed;
    return o;
}

std::vector<std::string> all_slugs() {
    std::vector<std::string> slugs;
    for (const auto& section : generator_spec().sections) slugs.push_back(section.slug);
    return slugs;
}

std::string right_answer(const PracticeItem& item) {
    return testing::answer_text(item.solution.answer.shape, item.solution.answer.values);
}

// The right answer with its first value off by one: wrong in one component.
std::string wrong_answer(const PracticeItem& item) {
    std::vector<Number> values = item.solution.answer.values;
    values[0] = values[0] + Number(1);
    return testing::answer_text(item.solution.answer.shape, values);
}

std::string key_of(const PracticeItem& item) {
    return std::to_string(item.exercise.prompt) + "|" + canonical_key(item.exercise.problem);
}

// Plays a session answering every exercise right at once; the keys of what it showed.
std::vector<std::string> play_right(const PracticeOptions& o) {
    PracticeSession session(o, generator_spec());
    std::vector<std::string> keys;
    while (!session.over()) {
        keys.push_back(key_of(session.current()));
        EXPECT_EQ(session.answer(right_answer(session.current())).verdict, Verdict::Correct);
        EXPECT_FALSE(session.next());
    }
    return keys;
}

TEST(PracticeSession, CountExercisesWhenEverythingIsRight) {
    const std::vector<std::string> keys = play_right(options(all_slugs(), 7, 3));
    EXPECT_EQ(keys.size(), 7u);
    EXPECT_EQ(std::set<std::string>(keys.begin(), keys.end()).size(), 7u) << "no exercise twice";
}

TEST(PracticeSession, SameSeedSameSessionOtherSeedAnother) {
    const auto a = play_right(options(all_slugs(), 6, 42));
    EXPECT_EQ(a, play_right(options(all_slugs(), 6, 42)));
    EXPECT_NE(a, play_right(options(all_slugs(), 6, 43)));
}

TEST(PracticeSession, EachRoundVisitsDifferentKindsInChapterOrder) {
    // 18 kinds: a session of 18 shows each once, in chapter order.
    PracticeSession session(options(all_slugs(), 18, 5), generator_spec());
    std::vector<Kind> kinds;
    while (!session.over()) {
        kinds.push_back(session.current().exercise.problem.kind);
        session.answer(right_answer(session.current()));
        session.next();
    }
    ASSERT_EQ(kinds.size(), 18u);
    EXPECT_TRUE(std::is_sorted(kinds.begin(), kinds.end()));
    EXPECT_EQ(std::set<Kind>(kinds.begin(), kinds.end()).size(), 18u);
}

TEST(PracticeSession, ExerciseSeedsComeFromTheSessionSeed) {
    PracticeSession session(options({"product"}, 2, 9), generator_spec());
    EXPECT_EQ(session.current().seed, derive_seed(9, "exercise-1"));
    EXPECT_EQ(session.current().number, 1);
    EXPECT_EQ(session.current().exercise.id, "product-1");
    EXPECT_EQ(session.current().exercise.section, "product");
}

TEST(PracticeSession, AWrongKindComesBackOnceWithNewNumbers) {
    // Four kinds from two sections, one of each: nothing of a kind is still to come.
    PracticeSession session(options({"product", "norm", "dot", "rotation"}, 4, 11), generator_spec());
    const PracticeItem first = session.current();
    EXPECT_EQ(session.answer(wrong_answer(first)).verdict != Verdict::Correct, true);
    EXPECT_EQ(session.remaining(), 3u);
    EXPECT_EQ(session.answer(right_answer(first)).verdict, Verdict::Correct);
    EXPECT_TRUE(session.next());
    EXPECT_EQ(session.remaining(), 3u) << "three planned left, the comeback among them";
    // It comes back as the third exercise from the one just done.
    std::vector<const PracticeItem*> shown;
    for (int i = 0; i < 2; ++i) {
        EXPECT_FALSE(session.current().repeat_of);
        EXPECT_NE(session.current().exercise.problem.kind, first.exercise.problem.kind);
        session.answer(right_answer(session.current()));
        EXPECT_FALSE(session.next());
    }
    const PracticeItem again = session.current();
    EXPECT_EQ(again.number, 4);
    ASSERT_TRUE(again.repeat_of);
    EXPECT_EQ(*again.repeat_of, 1);
    EXPECT_EQ(again.exercise.problem.kind, first.exercise.problem.kind);
    EXPECT_NE(canonical_key(again.exercise.problem), canonical_key(first.exercise.problem));
    // Wrong again: a comeback does not come back itself, so the session ends.
    session.skip();
    EXPECT_TRUE(session.next() == false);
    session.answer(right_answer(session.current()));
    EXPECT_FALSE(session.next());
    EXPECT_TRUE(session.over());
    EXPECT_EQ(session.items().size(), 5u);
}

TEST(PracticeSession, SkipAndTheWholeSolutionBringTheKindBack) {
    PracticeSession skipped(options({"product", "norm"}, 2, 2), generator_spec());
    skipped.skip();
    EXPECT_TRUE(skipped.next());
    EXPECT_EQ(skipped.remaining(), 1u); // the comeback after the one planned exercise left

    PracticeSession shown(options({"product", "norm"}, 2, 2), generator_spec());
    shown.show_steps();
    shown.answer(right_answer(shown.current()));
    EXPECT_FALSE(shown.items().back().solved_unaided());
    EXPECT_TRUE(shown.next());
    EXPECT_EQ(shown.remaining(), 1u);
}

TEST(PracticeSession, AKindStillToComeIsNotAddedAgain) {
    // Only products: the next planned product is the comeback.
    PracticeSession session(options({"product"}, 3, 4), generator_spec());
    session.answer(wrong_answer(session.current()));
    session.skip();
    EXPECT_TRUE(session.next());
    EXPECT_EQ(session.remaining(), 1u);
    session.answer(right_answer(session.current()));
    session.next();
    session.answer(right_answer(session.current()));
    session.next();
    EXPECT_TRUE(session.over());
    EXPECT_EQ(session.items().size(), 3u);
}

TEST(PracticeSession, EverySessionEndsWithinTwiceTheCount) {
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
        PracticeSession session(options(all_slugs(), 10, seed), generator_spec());
        int guard = 0;
        while (!session.over() && guard++ < 1000) {
            session.skip();
            session.next();
        }
        EXPECT_TRUE(session.over());
        EXPECT_EQ(session.items().size(), 20u) << "every planned exercise skipped comes back once";
    }
}

TEST(PracticeSession, HintsRevealTheStepsOneAtATime) {
    PracticeSession session(options({"product"}, 1, 8), generator_spec());
    const std::size_t steps = step_count(session.current().solution);
    ASSERT_GT(steps, 3u); // 4 steps, 3 of them nested in the third
    for (std::size_t i = 1; i <= steps; ++i) EXPECT_EQ(session.hint(), std::optional<std::size_t>(i));
    EXPECT_EQ(session.hint(), std::nullopt);
    EXPECT_EQ(session.current().hints, steps);
    std::size_t hint_events = 0;
    for (const auto& e : session.current().events) hint_events += e.type == PracticeEventType::Hint;
    EXPECT_EQ(hint_events, steps) << "a hint with nothing left is not recorded";
}

TEST(PracticeSession, StepCountCountsNestedSteps) {
    Solution s;
    s.steps = {Step{"a", {}, {}}, Step{"b", {}, {Step{"b1", {}, {}}, Step{"b2", {}, {Step{"b21", {}, {}}}}}}};
    EXPECT_EQ(step_count(s), 5u);
}

TEST(PracticeSession, AnUnreadableAnswerDoesNotCount) {
    PracticeSession session(options({"product"}, 1, 6), generator_spec());
    EXPECT_EQ(session.answer("[1, 2, 3").verdict, Verdict::Invalid);
    EXPECT_EQ(session.current().outcome, PracticeOutcome::Open);
    EXPECT_EQ(session.current().wrong_attempts(), 0);
    EXPECT_EQ(session.answer(right_answer(session.current())).verdict, Verdict::Correct);
    EXPECT_TRUE(session.current().solved_unaided());
    EXPECT_FALSE(session.next());
    const PracticeSummary s = session.summary();
    EXPECT_EQ(s.invalid_attempts, 1);
    EXPECT_EQ(s.wrong_attempts, 0);
    EXPECT_EQ(s.first_try, 1);
    EXPECT_TRUE(s.review.empty());
}

TEST(PracticeSession, SummaryCountsScoreHintsMistakesAndSections) {
    // product, then norm: a round keeps the order of the sections.
    PracticeSession session(options({"product", "norm:norm"}, 2, 21), generator_spec());
    const PracticeItem product = session.current();
    ASSERT_EQ(product.exercise.problem.kind, Kind::Product);
    const std::vector<Mistake> mistakes = common_mistakes(product.exercise.problem);
    const auto order = std::find_if(mistakes.begin(), mistakes.end(), [](const Mistake& m) { return m.key == "product.order"; });
    ASSERT_NE(order, mistakes.end());
    const std::string swapped = testing::answer_text(order->shape, order->values);
    EXPECT_EQ(session.answer(swapped).mistake, std::optional<std::string>("product.order"));
    EXPECT_EQ(session.answer(swapped).mistake, std::optional<std::string>("product.order"));
    session.hint();
    session.answer(right_answer(session.current()));
    EXPECT_TRUE(session.next()); // product comes back after the norm
    EXPECT_EQ(session.current().exercise.problem.kind, Kind::Norm);
    session.answer(right_answer(session.current()));
    EXPECT_FALSE(session.next());
    ASSERT_FALSE(session.over());
    EXPECT_EQ(session.current().exercise.problem.kind, Kind::Product);
    session.end(PracticeEnd::Quit);
    EXPECT_TRUE(session.over());
    EXPECT_EQ(session.ended_by(), PracticeEnd::Quit);
    EXPECT_EQ(session.items().back().outcome, PracticeOutcome::Unfinished);
    EXPECT_THROW((void)session.current(), std::logic_error);

    const PracticeSummary s = session.summary();
    EXPECT_EQ(s.shown, 3);
    EXPECT_EQ(s.correct, 2);
    EXPECT_EQ(s.first_try, 1);
    EXPECT_EQ(s.skipped, 0);
    EXPECT_EQ(s.wrong_attempts, 2);
    EXPECT_EQ(s.hints, 1);
    ASSERT_EQ(s.mistakes.size(), 1u);
    EXPECT_EQ(s.mistakes[0], (std::pair<std::string, int>{"product.order", 2}));
    EXPECT_EQ(s.review, std::vector<std::string>{"product"}); // the untouched last one does not add to it
}

TEST(PracticeSession, ReviewListsSectionsInChapterOrder) {
    // Product, norm and length: all three kinds are planned, the product first.
    PracticeSession session(options({"product", "norm"}, 3, 3), generator_spec());
    EXPECT_EQ(session.current().exercise.problem.kind, Kind::Product);
    while (!session.over()) {
        session.skip();
        session.next();
    }
    EXPECT_EQ(session.summary().review, (std::vector<std::string>{"norm", "product"}));
    EXPECT_EQ(session.summary().skipped, 6);
}

TEST(PracticeSession, ActionsOnAFinishedExerciseAreBugs) {
    PracticeSession session(options({"product"}, 1, 1), generator_spec());
    EXPECT_THROW(session.next(), std::logic_error); // still open
    session.answer(right_answer(session.current()));
    EXPECT_THROW(session.answer("1"), std::logic_error);
    EXPECT_THROW(session.hint(), std::logic_error);
    EXPECT_THROW(session.skip(), std::logic_error);
}

TEST(PracticeSession, BadOptionsAreErrors) {
    EXPECT_THROW(PracticeSession(options({"product"}, 0, 1), generator_spec()), Error);
    EXPECT_THROW(PracticeSession(options({"product"}, 101, 1), generator_spec()), Error);
    EXPECT_THROW(PracticeSession(options({"nonsense"}, 3, 1), generator_spec()), Error);
    EXPECT_THROW(PracticeSession(options({}, 3, 1), generator_spec()), Error);
}

} // namespace
} // namespace qtutor
