// The real content/sections.json: it parses, covers the chapter, its prompts
// name the right operands, and bad content is rejected with a precise message.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "qtutor/content/content.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/catalog/content_catalog.hpp"

namespace qtutor {
namespace {

using Names = std::set<std::string>;

// What the prompts of each kind must name, written out here independently of
// placeholders_for (rotate has two forms).
std::vector<Names> expected_placeholders(Kind kind) {
    switch (kind) {
        case Kind::Dot:
        case Kind::Add:
        case Kind::Product:
        case Kind::Angle: return {{"q1", "q2"}};
        case Kind::Combine: return {{"a", "b", "q1", "q2"}};
        case Kind::FromParts: return {{"real", "v"}};
        case Kind::Vector: return {{"v"}};
        case Kind::Rotation:
        case Kind::Exp:
        case Kind::Rodrigues: return {{"axis", "angle"}};
        case Kind::Rotate: return {{"q", "v"}, {"axis", "angle", "v"}};
        case Kind::Units: return {{"units"}};
        case Kind::Compose: return {{"axis1", "angle1", "axis2", "angle2"}};
        case Kind::FromMatrix: return {{"matrix"}};
        default: return {{"q"}};
    }
}

Names names_in(std::string_view prompt) {
    Names names;
    for (const auto name : prompt_placeholders(prompt)) names.emplace(name);
    return names;
}

TEST(ContentCatalog, ParsesAndHasTheFourteenSectionsInOrder) {
    const GeneratorSpec& spec = generator_spec();
    std::vector<std::string> slugs;
    std::vector<std::string> chapters;
    std::vector<std::string> optional;
    for (const auto& s : spec.sections) {
        if (s.optional) {
            optional.push_back(s.slug);
            continue;
        }
        slugs.push_back(s.slug);
        chapters.push_back(s.chapter);
        EXPECT_FALSE(s.title.empty()) << s.slug;
        EXPECT_FALSE(s.rule.text.empty() || s.rule.latex.empty() || s.rule.ascii.empty()) << s.slug;
    }
    EXPECT_EQ(slugs, (std::vector<std::string>{"parts", "norm", "normalize", "conjugate", "inverse", "dot", "sums",
                                               "product", "rotation", "angle", "exponential", "vector", "rotate",
                                               "matrix"}));
    EXPECT_EQ(chapters, (std::vector<std::string>{"1", "2", "2", "3", "4", "5.a", "5.b", "5.c", "6", "7", "8", "9.a",
                                                  "9.b", "10"}));
    // Issue 16's, after the chapter's fourteen: `all` leaves them out.
    EXPECT_EQ(optional, (std::vector<std::string>{"units", "compose", "from-matrix", "axis-angle", "word-problems"}));
    EXPECT_EQ(spec.sections.size(), 19U);
    EXPECT_EQ(resolve_sections({"all"}, spec), slugs);
}

TEST(ContentCatalog, EveryKindIsTaughtInExactlyOneSection) {
    for (const KindInfo& info : all_kinds()) {
        int sections = 0;
        for (const auto& s : generator_spec().sections) {
            const KindSpec* k = s.find_kind(info.kind);
            // A word problem tells a kind again, as a story (test_word_problems.cpp).
            sections += k != nullptr && k->story.empty() ? 1 : 0;
        }
        EXPECT_EQ(sections, 1) << info.name;
    }
    EXPECT_EQ(section_of(Kind::Rodrigues).slug, "matrix");
    EXPECT_EQ(section_of(Kind::Combine).slug, "sums");
    EXPECT_EQ(section_of(Kind::Length).slug, "norm");
}

TEST(ContentCatalog, EveryPromptNamesExactlyTheOperandsOfItsKind) {
    const std::set<std::string> valid{"q",     "q1",    "q2",    "a",      "b",     "real",  "v",
                                      "axis",  "angle", "units", "axis1", "angle1", "axis2", "angle2", "matrix"};
    for (const KindInfo& info : all_kinds()) {
        const int count = prompt_count(info.kind);
        const auto forms = expected_placeholders(info.kind);
        EXPECT_GE(count, 3 * static_cast<int>(forms.size())) << info.name;
        std::set<Names> seen;
        for (int i = 0; i < count; ++i) {
            const std::string_view prompt = prompt_template(info.kind, i);
            const Names names = names_in(prompt);
            for (const auto& name : names) EXPECT_TRUE(valid.contains(name)) << name << " in " << prompt;
            EXPECT_TRUE(std::find(forms.begin(), forms.end(), names) != forms.end()) << info.name << ": " << prompt;
            seen.insert(names);
            // The form recorded for the generator matches the placeholders.
            const KindSpec& spec = *section_of(info.kind).find_kind(info.kind);
            const OperandForm form = spec.prompt_forms[static_cast<std::size_t>(i)];
            EXPECT_EQ((names == Names{"axis", "angle", "v"}), form == OperandForm::AxisAngle) << prompt;
        }
        EXPECT_EQ(seen.size(), forms.size()) << info.name << " lacks prompts for one of its forms";
    }
    EXPECT_EQ(prompt_template(Kind::Norm, 0), "Calculate the norm N(q) of the quaternion q = {q}.");
    EXPECT_THROW(prompt_template(Kind::Norm, 99), std::out_of_range);
    EXPECT_THROW(prompt_template(Kind::Norm, -1), std::out_of_range);
}

TEST(ContentCatalog, RulesCarryTheChaptersSlipsCorrected) {
    EXPECT_NE(section("inverse").rule.text.find("q⁻¹ = q̃/N(q)"), std::string::npos);
    EXPECT_NE(section("rotation").rule.text.find("q q̃ = [N(q), 0, 0, 0]"), std::string::npos);
    EXPECT_NE(section("exponential").rule.text.find("2.71828"), std::string::npos);
    EXPECT_NE(section("rotate").rule.latex.find("\\tilde{q}"), std::string::npos);
    EXPECT_EQ(section("product").chapter, "5.c");
    EXPECT_THROW(section("quaternions"), Error);
}

TEST(ContentCatalog, GeneratesFromTheRealSpec) {
    std::vector<std::string> all;
    for (const auto& s : generator_spec().sections) all.push_back(s.slug);
    for (const Difficulty d : all_difficulties) {
        const auto exercises = generate_exercises(all, 3, d, generator_spec(), 42);
        ASSERT_EQ(exercises.size(), 19u * 3u);
        for (const auto& e : exercises) {
            const Names names = names_in(prompt_template(e));
            EXPECT_EQ(names.contains("axis") || names.contains("axis1"), e.problem.axis.has_value()) << e.id;
            EXPECT_EQ(names.contains("q"), e.problem.quaternions.size() == 1) << e.id;
        }
    }
    EXPECT_EQ(resolve_sections({"product", "inverse"}, generator_spec()), (std::vector<std::string>{"product", "inverse"}));
}

TEST(ContentCatalog, PlaceholderParsing) {
    EXPECT_EQ(prompt_placeholders("If q1 = {q1} and q2 = {q2}, find q1 q2."), (std::vector<std::string_view>{"q1", "q2"}));
    EXPECT_TRUE(prompt_placeholders("no operands").empty());
    EXPECT_THROW(prompt_placeholders("q = {q"), std::logic_error);
    EXPECT_THROW(prompt_placeholders("q = q}"), std::logic_error);
    EXPECT_THROW(prompt_placeholders("q = {}"), std::logic_error);
    EXPECT_THROW(prompt_placeholders("q = {{q}}"), std::logic_error);
    EXPECT_EQ(placeholders_for(Kind::Rotate, OperandForm::AxisAngle), (std::vector<std::string_view>{"angle", "axis", "v"}));
    EXPECT_TRUE(placeholders_for(Kind::Norm, OperandForm::AxisAngle).empty());
    EXPECT_EQ(placeholder_names().size(), 15u);
}

// Mutates the real file and expects parse_sections_content to reject it with a
// message that contains `expected`.
void expect_rejected(const std::function<void(nlohmann::json&)>& mutate, const std::string& expected) {
    nlohmann::json json = nlohmann::json::parse(content::file("sections.json"));
    mutate(json);
    try {
        parse_sections_content(json.dump());
        ADD_FAILURE() << "accepted; expected: " << expected;
    } catch (const std::logic_error& e) {
        EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
}

TEST(ContentCatalog, BadContentIsRejectedPrecisely) {
    EXPECT_NO_THROW(parse_sections_content(content::file("sections.json")));
    expect_rejected([](auto& j) { j["sections"][1]["exercises"][0]["kind"] = "nrom"; },
                    "sections[1].exercises[0].kind: unknown kind \"nrom\"");
    expect_rejected([](auto& j) { j["sections"][1]["exercises"][0]["prompts"][1] = "Find N(q) for q = {qq}."; },
                    "sections[1].exercises[0].prompts[1]: unknown placeholder {qq}");
    expect_rejected([](auto& j) { j["sections"][1]["exercises"][0]["prompts"][0] = "Find N(q) for q1 = {q1}."; },
                    "a norm prompt must name exactly {q}, this one names {q1}");
    expect_rejected([](auto& j) { j["sections"][13]["exercises"][0]["prompts"][0] = "Find the matrix of q = {q."; },
                    "sections[13].exercises[0].prompts[0]: '{' without '}'");
    expect_rejected([](auto& j) { j["sections"][1]["exercises"][0]["prompts"] = nlohmann::json::array(); },
                    "sections[1].exercises[0].prompts: must not be empty");
    expect_rejected([](auto& j) { j["sections"][2]["exercises"].push_back(j["sections"][1]["exercises"][0]); },
                    "kind \"norm\" is already in another section");
    expect_rejected([](auto& j) { j["sections"][2]["slug"] = "norm"; }, "slug \"norm\" appears twice");
    expect_rejected([](auto& j) { j["sections"][2]["slug"] = "length"; }, "is the name of a kind of another section");
    expect_rejected([](auto& j) { j["sections"][0].erase("rule"); }, "sections[0]: missing key \"rule\"");
    expect_rejected([](auto& j) { j["difficulties"]["easy"]["components"]["maximum"] = 3; },
                    "difficulties.easy.components: unknown key \"maximum\"");
    expect_rejected([](auto& j) { j["difficulties"]["easy"]["angles"]["degrees"][0] = 0; },
                    "difficulties.easy.angles.degrees[0]: 0 is outside [1, 359]");
    expect_rejected([](auto& j) { j["difficulties"]["easy"]["angles"]["avoid_exact"] = true; },
                    "difficulties.easy.angles: no angle is left to draw");
    expect_rejected([](auto& j) { j["difficulties"]["medium"]["axes"]["list"] = {{0, 0, 0}}; },
                    "difficulties.medium.axes: give either \"list\" or \"max\"");
    expect_rejected([](auto& j) { j["difficulties"]["easy"]["axes"]["list"][0] = {0, 0, 0}; },
                    "difficulties.easy.axes.list[0]: the zero vector is not an axis");
    expect_rejected([](auto& j) { j["difficulties"]["hard"]["components"]["roots"]["radicands"][0] = 8; },
                    "8 is not square-free");
    expect_rejected([](auto& j) { j["difficulties"]["easy"]["perfect_square_norm"][0] = "dot"; },
                    "only length, normalize and inverse can ask for a perfect-square N(q)");
    expect_rejected([](auto& j) { j["difficulties"].erase("hard"); }, "difficulties: missing key \"hard\"");
    expect_rejected([](auto& j) { j["difficulties"]["medium"]["caps"]["radicand"] = 0; },
                    "difficulties.medium.caps.radicand: 0 is outside [1, 1000000000]");
    expect_rejected([](auto& j) { j["difficulties"]["easy"]["caps"].erase("surds"); },
                    "difficulties.easy.caps: missing key \"surds\"");
    expect_rejected([](auto& j) { j["sections"][7]["exercises"][0]["points"] = 6; },
                    "sections[7].exercises[0].points: a product answer is checked in 4 shares, so its points must be a multiple of 4");
    expect_rejected([](auto& j) { j["sections"][0]["exercises"][0]["points"] = 4; },
                    "sections[0].exercises[0].points: a parts answer is checked in 6 shares");
    expect_rejected([](auto& j) { j["sections"][1]["exercises"][0]["points"] = 0; },
                    "sections[1].exercises[0].points: 0 is outside [1, 100]");
    expect_rejected([](auto& j) { j["sections"][1]["exercises"][0].erase("points"); },
                    "sections[1].exercises[0]: missing key \"points\"");
    // Word problems (sections[18]): a story is worth its kind's points, named once, of a kind taught elsewhere.
    expect_rejected([](auto& j) { j["sections"][18]["exercises"][0]["points"] = 8; },
                    "sections[18].exercises[0]: unknown key \"points\"");
    expect_rejected([](auto& j) { j["sections"][18]["exercises"][1]["story"] = "robot-joint"; },
                    "sections[18].exercises[1].story: story \"robot-joint\" appears twice");
    expect_rejected([](auto& j) { j["sections"][18]["exercises"][1]["kind"] = "compose"; },
                    "sections[18].exercises[1].kind: kind \"compose\" is twice in the section");
    expect_rejected(
        [](auto& j) {
            j["sections"][18]["exercises"][1].erase("story");
            j["sections"][18]["exercises"][1]["points"] = 9;
        },
        "sections[18].exercises[1]: a section has stories in all its exercises or in none");
    expect_rejected([](auto& j) { j["sections"].erase(15); },
                    "sections[17].exercises[0].kind: the story \"robot-joint\" tells a kind no section teaches");
    EXPECT_THROW(parse_sections_content("{ not json"), std::logic_error);
}

} // namespace
} // namespace qtutor
