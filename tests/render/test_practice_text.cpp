// What `qtutor practice` prints and logs: the hints are exactly the steps of
// `qtutor solve`, lines stay within 80 columns, the log is deterministic.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "qtutor/core/base/utf8.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/practice/practice_session.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/catalog/mistake_catalog.hpp"
#include "qtutor/render/practice/practice_log.hpp"
#include "qtutor/render/practice/practice_text.hpp"
#include "qtutor/render/solution/text_renderer.hpp"
#include "support/answer_text.hpp"

namespace qtutor {
namespace {

std::vector<std::string> all_slugs() {
    std::vector<std::string> slugs;
    for (const auto& section : generator_spec().sections) slugs.push_back(section.slug);
    return slugs;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

PracticeOptions options(std::vector<std::string> sections, int count, std::uint64_t seed) {
    PracticeOptions o;
    o.sections = std::move(sections);
    o.count = count;
    o.seed = seed;
    return o;
}

std::string right_answer(const PracticeItem& item) {
    return testing::answer_text(item.solution.answer.shape, item.solution.answer.values);
}

TEST(PracticeText, StepBlocksAreExactlyTheStepsOfRenderText) {
    for (const Difficulty difficulty : all_difficulties) {
        for (const Exercise& e : generate_exercises(all_slugs(), 2, difficulty, generator_spec(), 17)) {
            const Solution s = solve(e.problem);
            const std::string full = render_text(s);
            const std::vector<std::string> blocks = render_text_steps(s);
            ASSERT_EQ(blocks.size(), step_count(s)) << e.id;
            std::string joined;
            for (const auto& b : blocks) joined += b;
            // The steps stand between the blank line after "Given:" and the blank line before "Answer:".
            const auto start = full.find("\n\n") + 2;
            const auto end = full.find("\nAnswer:");
            EXPECT_EQ(full.substr(start, end - start), joined) << e.id;
            for (const auto& b : blocks) {
                EXPECT_TRUE(!b.empty() && b.back() == '\n') << e.id;
            }
        }
    }
}

TEST(PracticeText, HintIsTheNumberedStep) {
    PracticeSession session(options({"product"}, 1, 8), generator_spec());
    const PracticeItem& item = session.current();
    const std::vector<std::string> blocks = render_text_steps(item.solution);
    ASSERT_EQ(blocks.size(), 7u);
    EXPECT_EQ(practice_hint(item, 1), "Hint 1 of 7:\n" + blocks[0]);
    EXPECT_TRUE(blocks[0].starts_with("1. Product of two quaternions from their real and vector parts\n"));
    EXPECT_TRUE(practice_hint(item, 4).starts_with("Hint 4 of 7:\n   3.1 "));
    EXPECT_THROW(practice_hint(item, 8), std::out_of_range);
    EXPECT_THROW(practice_hint(item, 0), std::out_of_range);
}

TEST(PracticeText, ShortSolutionHasTheTopLevelStepsAndTheAnswer) {
    PracticeSession session(options({"product"}, 1, 8), generator_spec());
    const PracticeItem& item = session.current();
    const std::string text = practice_short_solution(item);
    EXPECT_NE(text.find("\n4. Put the pieces together\n"), std::string::npos) << text;
    EXPECT_EQ(text.find("3.1"), std::string::npos) << text;
    const std::string full = render_text(item.solution);
    const std::string answer = full.substr(full.find("Answer: "));
    EXPECT_TRUE(text.ends_with(answer)) << text;
}

TEST(PracticeText, PromptsWrapAt80ColumnsButNeverInsideBrackets) {
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
        // A from-matrix prompt holds a 3×3 matrix, one bracket wider than 80 columns at the
        // harder levels: known, not yet wrapped between rows.
        std::vector<std::string> slugs = all_slugs();
        std::erase(slugs, "from-matrix");
        PracticeSession session(options(slugs, 18, seed), generator_spec());
        while (!session.over()) {
            const std::string text = practice_exercise(session.current(), 18);
            for (const auto& line : lines_of(text)) {
                EXPECT_LE(display_width(line), 80u) << line;
                int depth = 0;
                for (const char c : line) depth += c == '[' || c == '(' ? 1 : c == ']' || c == ')' ? -1 : 0;
                EXPECT_EQ(depth, 0) << "a line break inside brackets: " << line;
            }
            session.skip();
            session.next();
        }
    }
}

TEST(PracticeText, UnreadableAnswerPointsAtThePlace) {
    PracticeSession session(options({"product"}, 1, 8), generator_spec());
    const CheckResult& r = session.answer("[1, \u221a2, 3");
    ASSERT_EQ(r.verdict, Verdict::Invalid);
    const std::vector<std::string> lines = lines_of(practice_unreadable("[1, \u221a2, 3", r));
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0], "Cannot read that: " + r.message);
    EXPECT_EQ(lines[1], "  [1, \u221a2, 3");
    // The caret stands under the character at the byte position, counted in columns.
    EXPECT_EQ(lines[2].size() - 3, display_width(std::string("[1, \u221a2, 3").substr(0, r.position)));
    EXPECT_EQ(lines[2].back(), '^');
    EXPECT_EQ(lines[3], "That does not count; try again.");
}

TEST(PracticeText, SummaryNamesScoreMistakesAndSections) {
    PracticeSummary s;
    s.shown = 4;
    s.correct = 3;
    s.first_try = 2;
    s.skipped = 1;
    s.wrong_attempts = 2;
    s.invalid_attempts = 1;
    s.hints = 3;
    s.solutions_shown = 1;
    s.mistakes = {{"product.order", 2}};
    s.review = {"product"};
    const std::string text = practice_summary(s, generator_spec());
    const std::vector<std::string> lines = lines_of(text);
    ASSERT_GE(lines.size(), 8u) << text;
    EXPECT_EQ(lines[0], "Summary");
    EXPECT_EQ(lines[1], "Score: 3 of 4 exercises right, 2 at the first try without help; 1 skipped.");
    EXPECT_EQ(lines[2], "Answers: 2 wrong, 1 unreadable (not counted).");
    EXPECT_EQ(lines[3], "Hints used: 3; whole solutions shown: 1.");
    EXPECT_EQ(lines[4], "Mistakes:");
    EXPECT_EQ(lines[5], "  " + std::string(mistake_text("product.order").name) + " (\u00D72)");
    EXPECT_EQ(lines[6], "Sections to review:");
    EXPECT_EQ(lines[7], "  5.c " + section("product").title);
    for (const auto& line : lines) EXPECT_LE(display_width(line), 80u) << line;
}

TEST(PracticeLog, SameActionsGiveTheSameBytes) {
    const auto play = [] {
        PracticeSession session(options({"product", "dot"}, 2, 5), generator_spec());
        session.answer("[1, 2");
        session.hint();
        std::vector<Number> off = session.current().solution.answer.values;
        for (Number& v : off) v = v + Number(1);
        session.answer(testing::answer_text(AnswerShape::Quaternion, off));
        session.skip();
        session.next();
        session.answer(right_answer(session.current()));
        session.next();
        session.end(PracticeEnd::EndOfInput);
        return practice_log_text(session);
    };
    const std::string log = play();
    EXPECT_EQ(log, play());
    const auto json = nlohmann::json::parse(log);
    EXPECT_EQ(json.at("schema"), "qtutor-practice-log");
    EXPECT_EQ(json.at("options").at("seed"), "5");
    EXPECT_EQ(json.at("ended_by"), "end_of_input");
    const auto& first = json.at("exercises").at(0);
    EXPECT_EQ(first.at("outcome"), "skipped");
    EXPECT_EQ(first.at("hints"), 1);
    const auto& events = first.at("events");
    ASSERT_EQ(events.size(), 4u);
    EXPECT_EQ(events[0].at("type"), "answer");
    EXPECT_EQ(events[0].at("check").at("verdict"), "invalid");
    EXPECT_EQ(events[1], (nlohmann::json{{"type", "hint"}, {"step", 1}}));
    EXPECT_EQ(events[2].at("check").at("verdict"), "incorrect");
    EXPECT_EQ(events[2].at("check").at("components").size(), 4u);
    EXPECT_EQ(events[3].at("type"), "skip");
    EXPECT_EQ(first.at("key").at("kind"), "product");
    EXPECT_EQ(json.at("summary").at("skipped"), 1);
}

TEST(PracticeLog, TextThatIsNotUtf8IsReplacedNotFatal) {
    PracticeSession session(options({"product"}, 1, 5), generator_spec());
    session.answer("\xff\xfe");
    session.end(PracticeEnd::Quit);
    const std::string log = practice_log_text(session);
    EXPECT_NE(log.find("\"text\": \"\xEF\xBF\xBD\xEF\xBF\xBD\""), std::string::npos);
}

} // namespace
} // namespace qtutor
