// `qtutor sheet --plan FILE` through the real binary: a plan's counts, levels,
// points, angles and axes drive the sheet, and a bad plan is one line naming
// the place, exit 2, nothing written.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/answer_key_fixture.hpp"
#include "support/run_process.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using qtutor::testing::ProcessResult;
using qtutor::testing::run_process;

namespace {

fs::path write_plan(const std::string& name, const std::string& text) {
    const fs::path file = qtutor::testing::scratch_folder("plan-file-" + name) / "plan.json";
    std::ofstream(file, std::ios::binary) << text;
    return file;
}

ProcessResult sheet(std::vector<std::string> args) {
    args.insert(args.begin(), "sheet");
    args.push_back("--quiet");
    return run_process(QTUTOR_BINARY, args);
}

json key_of(const fs::path& folder) { return json::parse(qtutor::testing::read_text(folder / "answer-key.json")); }

// The items of the key's one variant whose section is `section`.
std::vector<json> items_of(const json& key, const std::string& section) {
    std::vector<json> items;
    for (const json& item : key.at("variants").at(0).at("items")) {
        if (item.at("section") == section) items.push_back(item);
    }
    return items;
}

// A sheet of one section as --sections, --count and --difficulty make it.
json uniform_key(const std::string& name, const std::string& section, int count, const std::string& level) {
    const fs::path out = qtutor::testing::scratch_folder("plan-uniform-" + name) / "out";
    const ProcessResult run = sheet({"--sections", section, "--count", std::to_string(count), "--difficulty", level,
                                     "--seed", "5", "--formats", "json", "--out", out.string()});
    EXPECT_EQ(run.status, 0) << run.err;
    return key_of(out);
}

std::vector<json> parameters(const std::vector<json>& items) {
    std::vector<json> all;
    for (const json& item : items) all.push_back(item.at("parameters"));
    return all;
}

} // namespace

TEST(SheetPlan, CountsLevelsAndPointsPerSection) {
    const fs::path plan = write_plan("drive", R"({
  "difficulty": "medium",
  "count": 2,
  "sections": [
    {"section": "norm", "count": 3, "difficulty": "easy", "points": 4},
    {"section": "product", "difficulty": "hard"},
    {"section": "rotate", "count": 1, "points": 12}
  ]
})");
    const fs::path out = qtutor::testing::scratch_folder("plan-drive") / "out";
    const ProcessResult run = sheet({"--plan", plan.string(), "--seed", "5", "--formats", "json,md", "--out", out.string()});
    ASSERT_EQ(run.status, 0) << run.err;
    const json key = key_of(out);
    EXPECT_EQ(key.at("sections"), json({"norm", "product", "rotate"}));
    EXPECT_EQ(key.at("plan").size(), 3u);
    EXPECT_EQ(key.at("plan").at(0), json({{"section", "norm"}, {"count", 3}, {"difficulty", "easy"}}));

    // Each section is the one --sections S --count N --difficulty L gives: a section
    // draws from its own stream, so its level and count are the plan's.
    const std::map<std::string, std::pair<int, std::string>> expected{
        {"norm", {3, "easy"}}, {"product", {2, "hard"}}, {"rotate", {1, "medium"}}};
    for (const auto& [section, plan_entry] : expected) {
        const std::vector<json> planned = items_of(key, section);
        ASSERT_EQ(planned.size(), static_cast<std::size_t>(plan_entry.first)) << section;
        const json alone = uniform_key(section, section, plan_entry.first, plan_entry.second);
        EXPECT_EQ(parameters(planned), parameters(items_of(alone, section))) << section;
        // And it differs from the other levels' draws, so the level did matter.
        for (const std::string other : {"easy", "medium", "hard"}) {
            if (other == plan_entry.second) continue;
            const json elsewhere = uniform_key(section + "-" + other, section, plan_entry.first, other);
            EXPECT_NE(parameters(planned), parameters(items_of(elsewhere, section))) << section << " " << other;
        }
    }
    for (const json& item : items_of(key, "norm")) EXPECT_EQ(item.at("points"), 4);
    for (const json& item : items_of(key, "rotate")) EXPECT_EQ(item.at("points"), 12);
    // product keeps its kind's default, as a sheet without a plan gives it.
    EXPECT_EQ(items_of(key, "product").at(0).at("points"), items_of(uniform_key("points", "product", 2, "hard"), "product").at(0).at("points"));
}

TEST(SheetPlan, AnglesAndAxesAreTheOnlyOnesDrawn) {
    const fs::path plan = write_plan("angles", R"({
  "count": 6,
  "sections": [
    {"section": "rotation", "angles": [90, 180], "axes": [[1, 0, 0], [0, 0, 1], [1, 2, 2]]},
    {"section": "exp", "count": 3, "angles": [120], "difficulty": "easy"}
  ]
})");
    const fs::path out = qtutor::testing::scratch_folder("plan-angles") / "out";
    const ProcessResult run = sheet({"--plan", plan.string(), "--formats", "json", "--out", out.string()});
    ASSERT_EQ(run.status, 0) << run.err;
    const json key = key_of(out);
    const std::set<std::string> axes{"(1, 0, 0)", "(0, 0, 1)", "(1, 2, 2)"};
    std::set<std::string> seen_angles;
    for (const json& item : items_of(key, "rotation")) {
        const json& names = item.at("parameters").at("operand_names");
        const json& operands = item.at("parameters").at("operands");
        ASSERT_EQ(names, json({"AXIS", "ANGLE"})) << item.dump();
        EXPECT_TRUE(axes.contains(operands.at(0).get<std::string>())) << item.dump();
        seen_angles.insert(operands.at(1).get<std::string>());
    }
    EXPECT_EQ(seen_angles, (std::set<std::string>{"90", "180"}));
    const std::vector<json> exps = items_of(key, "exponential"); // the section of the kind exp
    ASSERT_EQ(exps.size(), 3u);
    for (const json& item : exps) EXPECT_EQ(item.at("parameters").at("operands").at(1), "120") << item.dump();
    EXPECT_EQ(key.at("plan").at(0).at("angles"), json({90, 180}));
    EXPECT_EQ(key.at("plan").at(0).at("axes"), json({{1, 0, 0}, {0, 0, 1}, {1, 2, 2}}));
}

TEST(SheetPlan, AnglesReachTheUnitQuaternionsOfAMatrix) {
    // matrix draws q from rotations at medium only 50% of the time; a plan's angles make it
    // always. The section's other kind, rodrigues, takes the axis and angle themselves.
    const fs::path plan = write_plan("matrix", R"({"sections": [{"section": "matrix", "count": 4, "angles": [90], "axes": [[0, 0, 1], [1, 0, 0]]}]})");
    const fs::path out = qtutor::testing::scratch_folder("plan-matrix") / "out";
    const ProcessResult run = sheet({"--plan", plan.string(), "--formats", "json", "--out", out.string()});
    ASSERT_EQ(run.status, 0) << run.err;
    const std::set<std::string> rotations{"[sqrt(2)/2, 0, 0, sqrt(2)/2]", "[sqrt(2)/2, sqrt(2)/2, 0, 0]"};
    std::set<std::string> matrices;
    std::set<std::vector<std::string>> rodrigues;
    for (const json& item : items_of(key_of(out), "matrix")) {
        const json& operands = item.at("parameters").at("operands");
        if (item.at("kind") == "matrix") matrices.insert(operands.at(0).get<std::string>());
        if (item.at("kind") == "rodrigues") {
            rodrigues.insert(std::vector<std::string>{operands.at(0).get<std::string>(), operands.at(1).get<std::string>()});
        }
    }
    EXPECT_EQ(matrices, rotations);
    EXPECT_EQ(rodrigues, (std::set<std::vector<std::string>>{{"(0, 0, 1)", "90"}, {"(1, 0, 0)", "90"}}));
}

TEST(SheetPlan, ABadPlanIsOneLineNamingThePlaceAndWritesNothing) {
    struct Case {
        std::string plan;
        std::string message; // after "qtutor: error: PLAN: "
    };
    const std::vector<Case> cases{
        {R"({"sections": [{"section": "norm", "count": 80}]})", "sections[0].count: 80 is outside 1 to 50"},
        {R"({"sections": [{"section": "norm", "cuont": 3}]})",
         R"(sections[0].cuont: unknown key; a plan has "section", "count", "difficulty", "points", "angles", "axes")"},
        {R"({"sections": [{"section": "nrom"}]})", "sections[0].section: unknown section 'nrom'; valid: "},
        {R"({"sections": [{"section": "norm", "difficulty": "medum"}]})",
         R"(sections[0].difficulty: expected "easy", "medium" or "hard")"},
        {R"({"sections": [{"section": "norm"}, {"section": "2"}]})",
         "sections[1].section: '2' puts section norm on the sheet a second time (after sections[0])"},
        {R"({"sections": [{"section": "rotation", "axes": [[0, 0, 0]]}]})", "sections[0].axes[0]: (0, 0, 0) is no axis"},
        {R"({"sections": [{"section": "rotation", "angles": [90, 400]}]})", "sections[0].angles[1]: 400 is outside 1 to 360"},
        {R"({"sections": [{"section": "rotation", "axes": [[1, 2]]}]})",
         "sections[0].axes[0]: expected an axis as three whole numbers, [1, 2, 2]"},
        {R"({"sections": [{"section": "norm", "points": 0}]})", "sections[0].points: 0 is outside 1 to 100"},
        {R"({"sections": []})", "sections: expected a list that is not empty"},
        {R"({"count": 3})", R"(a plan needs "sections", the list of its sections)"},
        {"{\"sections\": [\n  {\"section\": \"norm\",}\n]}", "not valid JSON: parse error at line 2, column 22"},
        // Checked when drawn: the plan cannot be met.
        {R"({"sections": [{"section": "norm", "angles": [90]}]})",
         "section 'norm' draws no rotation, so angles and axes do not apply to it"},
        {R"({"sections": [{"section": "rotation", "count": 5, "angles": [90], "axes": [[1, 0, 0]]}]})",
         "section 'rotation' has too few different medium rotation exercises"},
    };
    for (const Case& c : cases) {
        const fs::path plan = write_plan("bad", c.plan);
        const fs::path out = qtutor::testing::scratch_folder("plan-bad") / "out";
        const ProcessResult run = sheet({"--plan", plan.string(), "--formats", "json,md", "--out", out.string()});
        EXPECT_EQ(run.status, 2) << c.plan;
        EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
        const bool names_file = run.err.find(plan.string() + ": " + c.message) != std::string::npos;
        const bool drawn = run.err.find("qtutor: error: " + c.message) != std::string::npos;
        EXPECT_TRUE(names_file || drawn) << c.plan << "\n" << run.err;
        EXPECT_FALSE(fs::exists(out)) << c.plan;
    }
}

TEST(SheetPlan, APlanReplacesTheOptionsItWouldContradict) {
    const fs::path plan = write_plan("excl", R"({"sections": [{"section": "norm"}]})");
    for (const std::vector<std::string>& extra :
         std::vector<std::vector<std::string>>{{"--count", "3"}, {"--sections", "norm"}, {"--difficulty", "easy"}, {"--points", "3"}}) {
        const fs::path out = qtutor::testing::scratch_folder("plan-excl") / "out";
        std::vector<std::string> args{"--plan", plan.string(), "--out", out.string()};
        args.insert(args.end(), extra.begin(), extra.end());
        const ProcessResult run = sheet(args);
        EXPECT_EQ(run.status, 2) << extra.front();
        EXPECT_EQ(run.err, "qtutor: error: " + extra.front() + " excludes --plan\n");
        EXPECT_FALSE(fs::exists(out));
    }
    const ProcessResult missing = sheet({"--plan", "no-such-plan.json", "--out", "never"});
    EXPECT_EQ(missing.status, 2);
    EXPECT_EQ(missing.err, "qtutor: error: no-such-plan.json: no such file\n");
}
