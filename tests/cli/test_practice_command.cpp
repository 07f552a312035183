// `qtutor practice` as a student runs it: the real binary, driven through its
// standard input. The exercises and their answers are not written into the test:
// they are derived from the same seed with the core API (a PracticeSession fed
// the same actions) and from `qtutor solve` on the same operands.
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/check/mistakes.hpp"
#include "qtutor/core/practice/practice_session.hpp"
#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/render/key/policy_text.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/catalog/mistake_catalog.hpp"
#include "support/answer_key_fixture.hpp"
#include "support/answer_text.hpp"
#include "support/run_process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace qtutor;
using namespace qtutor::testing;

namespace {

ProcessResult practice(std::vector<std::string> args, const std::string& input) {
    args.insert(args.begin(), "practice");
    return run_process(QTUTOR_BINARY, args, input);
}

std::string contains_message(const std::string& text, const std::string& part) {
    return text.find(part) == std::string::npos ? "'" + part + "' not in:\n" + text : "";
}

#define EXPECT_CONTAINS(text, part) EXPECT_EQ(contains_message((text), (part)), "")

// The parts of text after each occurrence of "answer> ": what the tutor replied to each line.
std::vector<std::string> replies(const std::string& out) {
    std::vector<std::string> parts;
    std::size_t at = out.find("answer> ");
    while (at != std::string::npos) {
        const std::size_t next = out.find("answer> ", at + 1);
        parts.push_back(out.substr(at, next == std::string::npos ? std::string::npos : next - at));
        at = next;
    }
    return parts;
}

PracticeOptions mirror_options(const std::vector<std::string>& sections, int count, std::uint64_t seed) {
    PracticeOptions o;
    o.sections = resolve_sections(sections, generator_spec());
    o.count = count;
    o.seed = seed;
    return o;
}

std::string right_answer(const PracticeItem& item) {
    return answer_text(item.solution.answer.shape, item.solution.answer.values);
}

// What `qtutor solve` prints for the item's problem.
std::string solve_output(const PracticeItem& item) {
    std::vector<std::string> args{"solve", std::string(kind_info(item.exercise.problem.kind).name)};
    for (const auto& operand : solve_operands(item.exercise.problem)) args.push_back(operand);
    const auto r = run_process(QTUTOR_BINARY, args);
    EXPECT_EQ(r.status, 0) << r.err;
    return r.out;
}

std::string answer_line(const std::string& solve_out) {
    const auto at = solve_out.find("Answer: ");
    return solve_out.substr(at, solve_out.find('\n', at) + 1 - at);
}

// The step "N." of solve's output: its lines up to the next step at the margin or the blank line.
std::string first_step(const std::string& solve_out) {
    const auto at = solve_out.find("\n1. ") + 1;
    const auto end = solve_out.find("\n2. ", at);
    return solve_out.substr(at, end + 1 - at);
}

std::string mistake_components_line(const std::vector<Number>& got, const std::vector<Number>& right) {
    const char* names[] = {"w", "x", "y", "z"};
    std::string line = "Components: ";
    for (std::size_t i = 0; i < 4; ++i) {
        // An answer that is a named mistake earns nothing for what it gets right.
        line += std::string(i ? ", " : "") + names[i] + (got[i] == right[i] ? " \u2713 (no credit)" : " \u2717");
    }
    return line + "\n";
}

// A session of product and dot (seed 5) with every kind of input, and its mirror.
struct WholeSession {
    PracticeItem product, dot, again;
    std::string swapped; // q₂q₁: the product in the wrong order
    std::string input;
    fs::path log;
    ProcessResult result;
};

const WholeSession& whole_session() {
    static const WholeSession w = [] {
        WholeSession s;
        PracticeSession mirror(mirror_options({"product", "dot"}, 2, 5), generator_spec());
        s.product = mirror.current();
        for (const Mistake& m : common_mistakes(s.product.exercise.problem)) {
            if (m.key == "product.order") s.swapped = answer_text(m.shape, m.values);
        }
        mirror.answer("[1, 2");
        mirror.answer(s.swapped);
        mirror.hint();
        mirror.show_steps();
        mirror.answer(right_answer(s.product));
        mirror.next();
        s.dot = mirror.current();
        mirror.skip();
        mirror.next();
        s.again = mirror.current();
        s.input = "help\n[1, 2\n" + s.swapped + "\nhint\nsteps\n" + right_answer(s.product) + "\nskip\nquit\n";
        s.log = fresh_folder("practice-whole") / "logs" / "session.json"; // the folder is made
        s.result = practice({"--sections", "product,dot", "--count", "2", "--seed", "5", "--log", s.log.string()}, s.input);
        return s;
    }();
    return w;
}

} // namespace

TEST(PracticeCommand, AWholeSessionThroughStdin) {
    const WholeSession& s = whole_session();
    ASSERT_FALSE(s.swapped.empty());
    ASSERT_EQ(s.product.exercise.problem.kind, Kind::Product);
    ASSERT_EQ(s.dot.exercise.problem.kind, Kind::Dot);
    ASSERT_EQ(s.again.exercise.problem.kind, Kind::Product);
    const ProcessResult& r = s.result;
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "qtutor: wrote " + s.log.string() + "\n");

    EXPECT_TRUE(r.out.starts_with("qtutor practice: 2 exercises from sections 5.c, 5.a, medium, seed 5.\n")) << r.out;
    // How answers are judged, in the checker's numbers, before the first exercise (wrapped to the terminal).
    std::string welcome = r.out.substr(0, r.out.find("\nExercise 1 of 2"));
    std::replace(welcome.begin(), welcome.end(), '\n', ' ');
    EXPECT_CONTAINS(welcome, answering_policy(CheckPolicy{}));
    EXPECT_CONTAINS(r.out, "\nExercise 1 of 2 \u00B7 Product of two quaternions (5.c)\n");

    const std::vector<std::string> parts = replies(r.out);
    ASSERT_EQ(parts.size(), 8u) << r.out;
    // help
    EXPECT_TRUE(parts[0].starts_with("answer> help\nCommands:\n  hint    the next step")) << parts[0];
    // unreadable: where and why, not counted
    EXPECT_TRUE(parts[1].starts_with("answer> [1, 2\nCannot read that: ")) << parts[1];
    EXPECT_CONTAINS(parts[1], "\n  [1, 2\n       ^\nThat does not count; try again.\n");
    // wrong, with the mistake named and the components
    const std::string solved = solve_output(s.product);
    std::vector<Number> swapped_values;
    for (const Mistake& m : common_mistakes(s.product.exercise.problem)) {
        if (m.key == "product.order") swapped_values = m.values;
    }
    EXPECT_CONTAINS(parts[2], "Verdict: incorrect\nScore: 0/4 (0)\n");
    EXPECT_CONTAINS(parts[2], mistake_components_line(swapped_values, s.product.solution.answer.values));
    EXPECT_CONTAINS(parts[2], "Mistake: Product in the wrong order\n  This is q\u2082q\u2081, not q\u2081q\u2082.");
    EXPECT_CONTAINS(parts[2], "Not yet. Try again, or type hint (step 1 of 7), steps or skip.\n");
    // hint: exactly step 1 of what `qtutor solve` prints
    EXPECT_EQ(parts[3], "answer> hint\nHint 1 of 7:\n" + first_step(solved));
    // steps: exactly what `qtutor solve` prints
    EXPECT_EQ(parts[4], "answer> steps\n" + solved);
    // right: said so, the short solution, and the kind comes back
    EXPECT_CONTAINS(parts[5], "Verdict: correct\n");
    EXPECT_CONTAINS(parts[5], "\nRight. The solution in short:\n1. ");
    EXPECT_CONTAINS(parts[5], answer_line(solved) + "Product of two quaternions comes back later with new numbers.\n\n"
                                                    "Exercise 2 of 3 \u00B7 Dot product of two quaternions (5.a)\n");
    // skip: the answer is shown, and the dot product comes back too
    EXPECT_TRUE(parts[6].starts_with("answer> skip\nSkipped. " + answer_line(solve_output(s.dot)) +
                                     "Dot product of two quaternions comes back later with new numbers.\n\n"
                                     "Exercise 3 of 4 \u00B7 Product of two quaternions (5.c), again with new numbers\n"))
        << parts[6];
    // quit: the summary
    const std::string summary = "answer> quit\n\nSummary\n"
                                "Score: 1 of 3 exercises right, 0 at the first try without help; 1 skipped.\n"
                                "Answers: 1 wrong, 1 unreadable (not counted).\n"
                                "Hints used: 1; whole solutions shown: 1.\n"
                                "Mistakes:\n"
                                "  Product in the wrong order (\u00D71)\n"
                                "Sections to review:\n"
                                "  5.a " + section("dot").title + "\n";
    EXPECT_TRUE(parts[7].starts_with(summary)) << parts[7];
    EXPECT_CONTAINS(parts[7], "\n  5.c " + section("product").title + "\n");
    EXPECT_TRUE(r.out.ends_with("\n")) << r.out;
}

TEST(PracticeCommand, TheLogHoldsTheWholeSession) {
    const WholeSession& s = whole_session();
    ASSERT_EQ(s.result.status, 0) << s.result.err;
    const json log = json::parse(read_text(s.log));
    EXPECT_EQ(log.at("schema"), "qtutor-practice-log");
    EXPECT_EQ(log.at("options"), (json{{"seed", "5"}, {"sections", {"product", "dot"}}, {"difficulty", "medium"}, {"count", 2}}));
    EXPECT_EQ(log.at("ended_by"), "quit");
    const json& exercises = log.at("exercises");
    ASSERT_EQ(exercises.size(), 3u);

    const json& first = exercises[0];
    EXPECT_EQ(first.at("outcome"), "correct");
    EXPECT_EQ(first.at("hints"), 1);
    EXPECT_EQ(first.at("steps_shown"), true);
    EXPECT_EQ(first.at("repeat_of"), nullptr);
    EXPECT_EQ(first.at("key").at("parameters").at("operands"), json(solve_operands(s.product.exercise.problem)));
    EXPECT_EQ("Answer: " + first.at("key").at("answer").at("text").get<std::string>() + "\n", answer_line(solve_output(s.product)));
    const json& events = first.at("events");
    ASSERT_EQ(events.size(), 5u);
    EXPECT_EQ(events[0].at("text"), "[1, 2");
    EXPECT_EQ(events[0].at("check").at("verdict"), "invalid");
    EXPECT_EQ(events[1].at("text"), s.swapped);
    EXPECT_EQ(events[1].at("check").at("verdict"), "incorrect");
    EXPECT_EQ(events[1].at("check").at("mistake").at("key"), "product.order");
    EXPECT_EQ(events[2], (json{{"type", "hint"}, {"step", 1}}));
    EXPECT_EQ(events[3], (json{{"type", "steps"}}));
    EXPECT_EQ(events[4].at("check").at("verdict"), "correct");

    EXPECT_EQ(exercises[1].at("outcome"), "skipped");
    EXPECT_EQ(exercises[1].at("events"), (json::array({{{"type", "skip"}}})));
    EXPECT_EQ(exercises[2].at("repeat_of"), 1);
    EXPECT_EQ(exercises[2].at("outcome"), "unfinished");
    EXPECT_NE(exercises[2].at("key").at("parameters"), first.at("key").at("parameters")) << "new numbers";

    const json& summary = log.at("summary");
    EXPECT_EQ(summary.at("shown"), 3);
    EXPECT_EQ(summary.at("correct"), 1);
    EXPECT_EQ(summary.at("skipped"), 1);
    EXPECT_EQ(summary.at("mistakes"), (json::array({{{"key", "product.order"}, {"count", 1}}})));
    EXPECT_EQ(summary.at("review"), (json{"dot", "product"}));
}

TEST(PracticeCommand, SameSeedSameAnswersSameSession) {
    const WholeSession& s = whole_session();
    const fs::path folder = fresh_folder("practice-replay");
    const auto again = practice({"--sections", "product,dot", "--count", "2", "--seed", "5", "--log",
                                 (folder / "session.json").string()},
                                s.input);
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_EQ(again.out, s.result.out);
    EXPECT_EQ(read_text(folder / "session.json"), read_text(s.log));

    const auto other = practice({"--sections", "product,dot", "--count", "2", "--seed", "6"}, s.input);
    ASSERT_EQ(other.status, 0) << other.err;
    EXPECT_NE(other.out, s.result.out);
}

TEST(PracticeCommand, AWrongKindComesBackWithNewNumbers) {
    PracticeSession mirror(mirror_options({"norm:norm"}, 1, 12), generator_spec());
    const PracticeItem first = mirror.current();
    std::vector<Number> off = first.solution.answer.values;
    off[0] = off[0] + Number(1);
    mirror.answer(answer_text(AnswerShape::Scalar, off));
    mirror.answer(right_answer(first));
    mirror.next();
    const PracticeItem second = mirror.current();
    const std::string input = answer_text(AnswerShape::Scalar, off) + "\n" + right_answer(first) + "\n" +
                              right_answer(second) + "\n";
    const auto r = practice({"--sections", "norm:norm", "--count", "1", "--seed", "12"}, input);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_CONTAINS(r.out, "\nExercise 1 of 1 \u00B7 Norm of a quaternion (2)\n");
    EXPECT_CONTAINS(r.out, "Verdict: incorrect\n");
    EXPECT_CONTAINS(r.out, "Norm of a quaternion comes back later with new numbers.\n\n"
                           "Exercise 2 of 2 \u00B7 Norm of a quaternion (2), again with new numbers\n");
    // New numbers: the second prompt names another quaternion.
    const std::string q1 = solve_operands(first.exercise.problem).at(0);
    const std::string q2 = solve_operands(second.exercise.problem).at(0);
    EXPECT_NE(q1, q2);
    EXPECT_CONTAINS(r.out, "Score: 2 of 2 exercises right, 1 at the first try without help.\n");
    // The input ends after the last exercise: the session was finished, not cut short.
    EXPECT_EQ(replies(r.out).size(), 3u);
}

TEST(PracticeCommand, EndOfInputEndsWithTheSummaryAndTheLog) {
    const fs::path folder = fresh_folder("practice-eof");
    const auto r = practice({"--sections", "rotation", "--count", "3", "--seed", "2", "--log", (folder / "s.json").string()},
                            "hint\n");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_CONTAINS(r.out, "answer> hint\nHint 1 of ");
    EXPECT_CONTAINS(r.out, "\nanswer> \n\nSummary\nScore: 0 of 1 exercise right, 0 at the first try without help.\n");
    EXPECT_CONTAINS(r.out, "Hints used: 1; whole solutions shown: 0.\n");
    const json log = json::parse(read_text(folder / "s.json"));
    EXPECT_EQ(log.at("ended_by"), "end_of_input");
    EXPECT_EQ(log.at("exercises").at(0).at("outcome"), "unfinished");
}

TEST(PracticeCommand, AnExistingLogIsRefusedBeforeTheSessionStarts) {
    const fs::path folder = fresh_folder("practice-existing");
    const fs::path log = write_text(folder / "session.json", "keep me");
    const auto r = practice({"--sections", "norm", "--seed", "1", "--log", log.string()}, "quit\n");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "qtutor: error: " + log.string() + " exists already (use --force to overwrite)\n");
    EXPECT_EQ(r.out, "") << "no exercise shown";
    EXPECT_EQ(read_text(log), "keep me");

    const auto forced = practice({"--sections", "norm", "--seed", "1", "--log", log.string(), "--force"}, "quit\n");
    EXPECT_EQ(forced.status, 0) << forced.err;
    EXPECT_EQ(json::parse(read_text(log)).at("ended_by"), "quit");
    // Nothing else is left in the folder: no staging files.
    int files = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) ++files;
    EXPECT_EQ(files, 1);
}

TEST(PracticeCommand, BadOptionsAreOneLine) {
    const auto section = practice({"--sections", "nonsense"}, "");
    EXPECT_EQ(section.status, 2);
    EXPECT_TRUE(section.err.starts_with("qtutor: error: unknown section 'nonsense'; valid: all; ")) << section.err;
    EXPECT_EQ(section.out, "");
    const auto count = practice({"--count", "0"}, "");
    EXPECT_EQ(count.status, 2);
    EXPECT_TRUE(count.err.starts_with("qtutor: error: --count")) << count.err;
    const auto folder = practice({"--log", fresh_folder("practice-folder").string()}, "");
    EXPECT_EQ(folder.status, 2);
    EXPECT_TRUE(folder.err.starts_with("qtutor: error: --log needs a file name")) << folder.err;
}

TEST(PracticeCommand, WithoutASeedOneIsDrawnAndShown) {
    const auto r = practice({"--sections", "norm", "--count", "1"}, "quit\n");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto at = r.out.find(", seed ");
    ASSERT_NE(at, std::string::npos) << r.out;
    const std::string seed = r.out.substr(at + 7, r.out.find('.', at) - at - 7);
    ASSERT_FALSE(seed.empty());
    // The seed shown replays the session.
    const auto replay = practice({"--sections", "norm", "--count", "1", "--seed", seed}, "quit\n");
    EXPECT_EQ(replay.out, r.out);
}
