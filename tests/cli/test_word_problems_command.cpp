// Word problems (issue 16) through the real binary: the optional section word-problems in
// sheets of every format (md, tex, json, html, moodle, and practice where the module is
// built) at every level, each item's story in its key (parameters.story, valid against the
// schema) and in the documents, the mapping step first in the keys; the plan file selecting
// the section with its count, level, points, angles and axes; `check` of a story item, its
// worked steps shown with the mapping; `all` without it; a key naming an unknown story refused.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "qtutor/catalog/phrase_catalog.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"
#include "support/answer_key_fixture.hpp"
#include "support/answer_key_schema.hpp"
#include "support/answer_text.hpp"
#include "support/run_process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace qtutor;
using namespace qtutor::testing;

namespace {

// The phrase of an item's story: the words of its mapping step.
std::string mapping_of(const json& item) {
    return std::string(phrase("story." + item.at("parameters").at("story").get<std::string>()));
}

} // namespace

TEST(WordProblemsCommand, TheSectionMakesSheetsInEveryFormatAtEveryLevel) {
    const bool practice = practice_pages_available();
    for (const std::string level : {"easy", "medium", "hard"}) {
        const fs::path out = sheet_in_every_format("word-problems-" + level, {"--sections", "word-problems", "--count", "4",
                                                                              "--seed", "12", "--difficulty", level});
        const json key = json::parse(read_text(out / "answer-key.json"));
        EXPECT_EQ(answer_key_schema_errors(key), 0U) << level;
        const auto& items = key.at("variants").at(0).at("items");
        ASSERT_EQ(items.size(), 4U);
        const std::string worksheet = read_text(out / "worksheet.md");
        const std::string answer_key = read_text(out / "answer-key.md");
        const std::string html = read_text(out / "answer-key.html");
        const std::string moodle = read_text(out / "moodle.xml");
        const std::vector<std::string> stories{"robot-joint", "drone-boom", "camera-gimbal", "satellite-attitude"};
        const std::vector<std::string> kinds{"compose", "rotate", "rotation", "matrix"};
        // A word of each story's wordings, found in every format.
        const std::vector<std::vector<std::string>> story_words{{"robot"}, {"drone"}, {"camera"}, {"satellite", "phone"}};
        for (std::size_t i = 0; i < items.size(); ++i) {
            const json& item = items[i];
            EXPECT_EQ(item.at("section"), "word-problems");
            EXPECT_EQ(item.at("parameters").at("story"), stories[i]) << level;
            EXPECT_EQ(item.at("kind"), kinds[i]) << level;
            const std::string prompt = item.at("prompt").at("markdown").get<std::string>();
            std::string word;
            for (const std::string& w : story_words[i]) {
                if (prompt.find(w) != std::string::npos) word = w;
            }
            ASSERT_FALSE(word.empty()) << prompt;
            EXPECT_NE(worksheet.find(prompt), std::string::npos) << level << " " << prompt;
            // The mapping is the first step, in every key.
            const json& first = item.at("steps").at(0);
            EXPECT_EQ(first.at("phrase"), mapping_of(item));
            EXPECT_NE(answer_key.find(mapping_of(item).substr(0, 30)), std::string::npos) << stories[i];
            // The kind's steps of the same operands follow.
            const Solution alone = solve(item_problem(item));
            EXPECT_EQ(item.at("steps").size(), alone.steps.size() + 1) << stories[i];
            EXPECT_NE(html.find(word), std::string::npos) << stories[i];
            EXPECT_NE(moodle.find(word), std::string::npos) << stories[i];
        }
        EXPECT_NE(read_text(out / "worksheet.tex").find("Word problems"), std::string::npos);
        EXPECT_NE(moodle.find("Word problems"), std::string::npos);
        if (practice) {
            const std::string page = read_text(out / "practice.html");
            EXPECT_NE(page.find("robot-joint"), std::string::npos);
        }
    }
}

TEST(WordProblemsCommand, AllLeavesItOutAndAKindNameMeansItsOwnSection) {
    const json key = json::parse(read_text(make_key(fresh_folder("word-problems-all"), {"--seed", "16"})));
    for (const auto& item : key.at("variants").at(0).at("items")) {
        EXPECT_NE(item.at("section"), "word-problems");
        EXPECT_FALSE(item.at("parameters").contains("story"));
    }
    const json compose = json::parse(read_text(make_key(fresh_folder("word-problems-kind"), {"--sections", "compose", "--seed", "16"})));
    for (const auto& item : compose.at("variants").at(0).at("items")) EXPECT_EQ(item.at("section"), "compose");
}

TEST(WordProblemsCommand, ThePlanFileSelectsTheSectionWithItsCountLevelPointsAnglesAndAxes) {
    const fs::path folder = fresh_folder("word-problems-plan");
    const fs::path plan = write_text(folder / "plan.json", R"({"sections": [
  {"section": "word-problems", "count": 3, "difficulty": "easy", "points": 10, "angles": [90], "axes": [[0, 0, 1], [1, 0, 0]]}
]})");
    const auto r = run_qtutor({"sheet", "--plan", plan.string(), "--seed", "3", "--formats", "json,md", "--quiet", "--out",
                               (folder / "out").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const json key = json::parse(read_text(folder / "out" / "answer-key.json"));
    EXPECT_EQ(answer_key_schema_errors(key), 0U);
    const auto& items = key.at("variants").at(0).at("items");
    ASSERT_EQ(items.size(), 3U);
    EXPECT_EQ(key.at("plan").at(0).at("section"), "word-problems");
    for (const auto& item : items) {
        EXPECT_EQ(item.at("points"), 10);
        const Problem p = item_problem(item);
        // Every angle 90° and every axis one of the plan's.
        for (const auto* angle : {&p.angle, &p.angle2}) {
            if (!*angle) continue;
            EXPECT_TRUE((*angle)->degrees == Number(90)) << item.at("id");
        }
        for (const auto* axis : {&p.axis, &p.axis2}) {
            if (!*axis) continue;
            EXPECT_TRUE(**axis == (Vec3{0, 0, 1}) || **axis == (Vec3{1, 0, 0})) << item.at("id");
        }
    }
    EXPECT_EQ(items.at(0).at("parameters").at("story"), "robot-joint");
    // The robot joint turns 90° about one of the axes, then 90° about the other.
    const Problem joint = item_problem(items.at(0));
    EXPECT_FALSE(*joint.axis == *joint.axis2);
}

TEST(WordProblemsCommand, CheckOfAStoryItemIsTheKindsCheckAndShowsTheMapping) {
    const fs::path key = make_key(fresh_folder("word-problems-check"), {"--sections", "word-problems", "--seed", "5", "--count", "1"});
    const json item = key_item(key, "word-problems-1");
    ASSERT_EQ(item.at("kind"), "compose");
    const Answer right = solve(item_problem(item)).answer;
    auto r = run_qtutor({"check", "--key", key.string(), "--item", "word-problems-1", "--answer",
                         answer_text(AnswerShape::Quaternion, right.values), "--show-steps"});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("Verdict: correct"), std::string::npos) << r.out;
    // The mapping's first words (the terminal wraps the phrase at 80 columns).
    EXPECT_NE(r.out.find("\n1. " + mapping_of(item).substr(0, 40)), std::string::npos) << r.out;
    // The wrong order, q₁q₂, is compose's named mistake here too: this item turns 180° about (0, 0, 3),
    // then 60° about (2, 2, −1), which do not commute.
    const Problem p = item_problem(item);
    const Quaternion wrong = rotation_quaternion(*p.axis, *p.angle) * rotation_quaternion(*p.axis2, *p.angle2);
    r = run_qtutor({"check", "--key", key.string(), "--item", "word-problems-1", "--answer",
                    answer_text(AnswerShape::Quaternion, {wrong.w, wrong.x, wrong.y, wrong.z}), "--format", "json"});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_EQ(json::parse(r.out).at("mistake").at("key"), "compose.order") << r.out;
}

TEST(WordProblemsCommand, AKeyNamingAnUnknownStoryOrAnotherKindsIsRefusedInOneLine) {
    const fs::path folder = fresh_folder("word-problems-bad-story");
    const fs::path key = make_key(folder, {"--sections", "word-problems", "--seed", "5", "--count", "1"});
    json document = json::parse(read_text(key));
    json& parameters = document.at("variants").at(0).at("items").at(0).at("parameters");
    for (const std::string story : {"no-such-story", "drone-boom"}) {
        parameters["story"] = story;
        const fs::path edited = write_text(folder / ("edited-" + story + ".json"), document.dump());
        const auto r = run_qtutor({"check", "--key", edited.string(), "--item", "word-problems-1", "--answer", "[1,0,0,0]"});
        EXPECT_EQ(r.status, 2) << story << ": " << r.out;
        EXPECT_NE(r.err.find("parameters.story"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    }
}

TEST(WordProblemsCommand, PracticeAtTheTerminalTellsTheStoryAndHintsTheMappingFirst) {
    const auto r = run_qtutor({"practice", "--sections", "word-problems", "--seed", "4"}, "hint\nquit\n");
    EXPECT_EQ(r.status, 0) << r.err;
    // With seed 4 the first exercise is the robot joint, and its first hint the mapping.
    EXPECT_NE(r.out.find("A robot's wrist joint turns first by"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Hint 1 of"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(":\n1. The wrist's two turns are about axes fixed in one frame"), std::string::npos) << r.out;
}
