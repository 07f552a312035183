// Kind axis-angle (issue 16) through the real binary: its optional section in sheets of
// every format (md, tex, json, html, moodle, and practice where the module is built) at
// every level, its key's answer {"axis": [x, y, z], "angle": degrees} read back, `check`
// showing what it read and accepting −v̂ at 180°, `solve` refusing a turn by nothing in
// one line, and `all` without it.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"
#include "support/answer_key_fixture.hpp"
#include "support/answer_text.hpp"
#include "support/run_process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace qtutor;
using namespace qtutor::testing;

TEST(AxisAngleCommand, ItsSectionMakesSheetsInEveryFormatAtEveryLevel) {
    const bool practice = practice_pages_available();
    for (const std::string level : {"easy", "medium", "hard"}) {
        const fs::path out = sheet_in_every_format("axis-angle-" + level, {"--sections", "axis-angle", "--count", "3",
                                                                           "--seed", "10", "--difficulty", level});
        const json key = json::parse(read_text(out / "answer-key.json"));
        const auto& items = key.at("variants").at(0).at("items");
        ASSERT_EQ(items.size(), 3U);
        const std::string worksheet = read_text(out / "worksheet.md");
        const std::string answer_key = read_text(out / "answer-key.md");
        for (const auto& item : items) {
            EXPECT_EQ(item.at("kind").get<std::string>(), "axis-angle");
            EXPECT_EQ(item.at("check").at("shape").get<std::string>(), "axis-angle");
            EXPECT_NE(worksheet.find(item.at("prompt").at("markdown").get<std::string>()), std::string::npos) << level;
            EXPECT_NE(answer_key.find(item.at("answer").at("latex").get<std::string>()), std::string::npos) << level;
            // The key's answer: a unit axis and an angle in (0°, 180°], the rotation the
            // operand performs (rotation(v̂, θ) is ±q/L(q)).
            const json& value = item.at("answer").at("value");
            ASSERT_EQ(value.at("axis").size(), 3U);
            const double x = value["axis"][0], y = value["axis"][1], z = value["axis"][2], theta = value["angle"];
            EXPECT_NEAR(x * x + y * y + z * z, 1.0, 1e-9);
            EXPECT_GT(theta, 0.0);
            EXPECT_LE(theta, 180.0 + 1e-9);
            const Problem p = item_problem(item);
            ASSERT_EQ(p.quaternions.size(), 1U);
            const Quaternion unit = normalized(p.quaternions[0]);
            const double half = theta * std::acos(-1.0) / 360.0;
            const double sign = unit.w.to_double() < 0 ? -1.0 : 1.0;
            EXPECT_NEAR(sign * unit.w.to_double(), std::cos(half), 1e-9);
            EXPECT_NEAR(sign * unit.x.to_double(), x * std::sin(half), 1e-9);
            EXPECT_NEAR(sign * unit.y.to_double(), y * std::sin(half), 1e-9);
            EXPECT_NEAR(sign * unit.z.to_double(), z * std::sin(half), 1e-9);
        }
        EXPECT_NE(read_text(out / "worksheet.tex").find("Axis and angle of a rotation quaternion"), std::string::npos);
        EXPECT_NE(read_text(out / "answer-key.html").find("Axis and angle of a rotation quaternion"), std::string::npos);
        const std::string moodle = read_text(out / "moodle.xml");
        EXPECT_NE(moodle.find("Axis and angle of a rotation quaternion"), std::string::npos);
        EXPECT_NE(moodle.find("<p>Angle: "), std::string::npos);
        if (practice) {
            EXPECT_NE(read_text(out / "practice.html").find("axis-angle"), std::string::npos);
        }
    }
}

TEST(AxisAngleCommand, AllAndChapterSixLeaveItOut) {
    for (const std::vector<std::string>& args : {std::vector<std::string>{"--seed", "16"}, {"--sections", "6", "--seed", "16"}}) {
        const json key = json::parse(read_text(make_key(fresh_folder("axis-angle-all"), args)));
        for (const auto& item : key.at("variants").at(0).at("items")) EXPECT_NE(item.at("kind"), "axis-angle");
    }
}

TEST(AxisAngleCommand, CheckShowsWhatItReadAndNamesTheUndoubledAngle) {
    const fs::path key = make_key(fresh_folder("axis-angle-check"), {"--sections", "axis-angle", "--seed", "5", "--count", "1"});
    const Problem p = item_problem(key_item(key, "axis-angle-1"));
    const Answer right = solve(p).answer;
    auto r = run_qtutor({"check", "--key", key.string(), "--item", "axis-angle-1", "--answer",
                         answer_text(AnswerShape::AxisAngle, right.values)});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("Verdict: correct"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Read as: v̂ = ("), std::string::npos) << r.out;
    std::vector<Number> halved = right.values;
    halved[3] = halved[3] / Number(2);
    r = run_qtutor({"check", "--key", key.string(), "--item", "axis-angle-1", "--answer",
                    answer_text(AnswerShape::AxisAngle, halved), "--format", "json"});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    const json report = json::parse(r.out);
    EXPECT_EQ(report.at("mistake").at("key"), "axis_angle.no_double") << r.out;
    EXPECT_EQ(report.at("read").at("shape"), "axis-angle") << r.out;
}

TEST(AxisAngleCommand, SolveShowsTheStepsAndRefusesATurnByNothingInOneLine) {
    const auto ok = run_qtutor({"solve", "axis-angle", "[1/2,1/2,1/2,1/2]"});
    EXPECT_EQ(ok.status, 0) << ok.err;
    EXPECT_NE(ok.out.find("θ = 120°"), std::string::npos) << ok.out;
    // Divided by sin 60° = √3/2: the chapter's 1/√3 (as normalize writes 1/√7).
    EXPECT_NE(ok.out.find("v̂ = (1/√3, 1/√3, 1/√3)"), std::string::npos) << ok.out;
    for (const std::string q : {"[1,0,0,0]", "[-2,0,0,0]", "[0,0,0,0]"}) {
        const auto r = run_qtutor({"solve", "axis-angle", q});
        EXPECT_EQ(r.status, 2) << q;
        EXPECT_TRUE(r.out.empty()) << r.out;
        ASSERT_FALSE(r.err.empty());
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    }
    EXPECT_EQ(run_qtutor({"solve", "axis-angle", "[1,2,3]"}).status, 2);
}
