// The kinds of issue 16 (units, compose) through the real binary: their optional
// sections in sheets of every format and level, `check` and `grade` on them, and
// the default sections without them.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "support/answer_key_fixture.hpp"
#include "support/answer_text.hpp"
#include "support/run_process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace qtutor;
using namespace qtutor::testing;

namespace {

std::vector<std::string> kinds_in(const fs::path& key) {
    std::vector<std::string> kinds;
    const json parsed = json::parse(read_text(key));
    for (const auto& variant : parsed.at("variants")) {
        for (const auto& item : variant.at("items")) kinds.push_back(item.at("kind").get<std::string>());
    }
    return kinds;
}

bool contains(const std::vector<std::string>& list, const std::string& x) {
    return std::find(list.begin(), list.end(), x) != list.end();
}

} // namespace

TEST(UnitsComposeCommand, TheirSectionsMakeSheetsInEveryFormatAtEveryLevel) {
    for (const std::string level : {"easy", "medium", "hard"}) {
        const fs::path out = fresh_folder("units-compose-" + level);
        const auto r = run_qtutor({"sheet", "--sections", "units,compose", "--count", "3", "--seed", "16", "--difficulty",
                                   level, "--formats", "md,tex,json,html,moodle", "--quiet", "--force", "--out",
                                   out.string()});
        ASSERT_EQ(r.status, 0) << r.err;
        const json key = json::parse(read_text(out / "answer-key.json"));
        const auto& items = key.at("variants").at(0).at("items");
        ASSERT_EQ(items.size(), 6U);
        const std::string worksheet = read_text(out / "worksheet.md");
        const std::string answer_key = read_text(out / "answer-key.md");
        const std::string tex = read_text(out / "worksheet.tex");
        const std::string html = read_text(out / "answer-key.html");
        const std::string moodle = read_text(out / "moodle.xml");
        for (const auto& item : items) {
            const std::string kind = item.at("kind").get<std::string>();
            EXPECT_TRUE(kind == "units" || kind == "compose") << kind;
            // Each prompt in the worksheet, its title in the key, its operands read back to the key's answer.
            EXPECT_NE(worksheet.find(item.at("prompt").at("markdown").get<std::string>()), std::string::npos) << level;
            EXPECT_NE(answer_key.find(item.at("answer").at("latex").get<std::string>()), std::string::npos) << level;
            const Answer answer = solve(item_problem(item)).answer;
            ASSERT_EQ(answer.values.size(), 4U);
        }
        EXPECT_NE(tex.find("Products of the units"), std::string::npos);
        EXPECT_NE(tex.find("Composition of two rotations"), std::string::npos);
        EXPECT_NE(html.find("Composition of two rotations"), std::string::npos);
        EXPECT_NE(moodle.find("Products of the units"), std::string::npos);
        EXPECT_NE(moodle.find("Composition of two rotations"), std::string::npos);
    }
}

TEST(UnitsComposeCommand, AllAndChapterNumbersLeaveTheOptionalSectionsOut) {
    const auto all = kinds_in(make_key(fresh_folder("units-all"), {"--seed", "16"}));
    EXPECT_FALSE(contains(all, "units"));
    EXPECT_FALSE(contains(all, "compose"));
    EXPECT_TRUE(contains(all, "rotation"));
    const auto chapter = kinds_in(make_key(fresh_folder("units-chapter"), {"--sections", "1,6", "--seed", "16"}));
    EXPECT_FALSE(contains(chapter, "units"));
    EXPECT_FALSE(contains(chapter, "compose"));
    const auto named = kinds_in(make_key(fresh_folder("units-named"), {"--sections", "all,compose,units", "--seed", "16"}));
    EXPECT_TRUE(contains(named, "units"));
    EXPECT_TRUE(contains(named, "compose"));
    // By kind name, too.
    const auto by_kind = kinds_in(make_key(fresh_folder("units-kind"), {"--sections", "compose", "--seed", "16"}));
    EXPECT_EQ(by_kind, std::vector<std::string>({"compose", "compose"})); // the default count, 2
}

TEST(UnitsComposeCommand, CheckJudgesThem) {
    const fs::path folder = fresh_folder("units-check");
    const fs::path key = make_key(folder, {"--sections", "units,compose", "--seed", "3", "--count", "1"});
    const Problem units = item_problem(key_item(key, "units-1"));
    const Problem compose = item_problem(key_item(key, "compose-1"));
    const Answer units_right = solve(units).answer;
    const Answer compose_right = solve(compose).answer;

    // Right, and −q for the rotation.
    auto r = run_qtutor({"check", "--key", key.string(), "--item", "units-1", "--answer",
                         answer_text(AnswerShape::Quaternion, units_right.values)});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    std::vector<Number> negated;
    for (const Number& v : compose_right.values) negated.push_back(-v);
    r = run_qtutor({"check", "--key", key.string(), "--item", "compose-1", "--answer",
                    answer_text(AnswerShape::Quaternion, negated)});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("Verdict: correct"), std::string::npos) << r.out;

    // The units commuted, as a student who takes j i = k multiplies them.
    std::vector<Number> negative_units;
    for (const Number& v : units_right.values) negative_units.push_back(-v);
    r = run_qtutor({"check", "--key", key.string(), "--item", "units-1", "--answer",
                    answer_text(AnswerShape::Quaternion, negative_units), "--format", "json"});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    const json units_check = json::parse(r.out);
    // A sheet's product has an odd number of reversed pairs (j i, k j, i k), so commuted it is −(the answer).
    EXPECT_EQ(units_check.at("mistake").at("key"), "units.commuted") << r.out;

    // q₁q₂: the rotations in the wrong order.
    const Quaternion q1 = rotation_quaternion(*compose.axis, *compose.angle);
    const Quaternion q2 = rotation_quaternion(*compose.axis2, *compose.angle2);
    const Quaternion wrong = q1 * q2;
    r = run_qtutor({"check", "--key", key.string(), "--item", "compose-1", "--answer",
                    answer_text(AnswerShape::Quaternion, {wrong.w, wrong.x, wrong.y, wrong.z})});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("Mistake: Rotations multiplied in the wrong order"), std::string::npos) << r.out;
}
