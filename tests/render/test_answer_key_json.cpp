#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/input/input_parser.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/base/random.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/render/solution/json_renderer.hpp"
#include "qtutor/render/solution/prompt_renderer.hpp"
#include "render/sheet_fixtures.hpp"

using namespace qtutor;
using nlohmann::json;
using qtutor::testing::hostile_name;
using qtutor::testing::make_variant;
using qtutor::testing::sample_header;

namespace {

const json& schema_document() {
    static const json schema = [] {
        std::ifstream in(std::string(QTUTOR_SCHEMA_DIR) + "/answer-key.v1.schema.json");
        return json::parse(in);
    }();
    return schema;
}

// The schema errors of a document; empty when it is valid.
std::string schema_errors(const json& document) {
    valijson::Schema schema;
    valijson::SchemaParser parser;
    valijson::adapters::NlohmannJsonAdapter schema_adapter(schema_document());
    parser.populateSchema(schema_adapter, schema);
    valijson::Validator validator;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter target(document);
    if (validator.validate(schema, target, &results)) return {};
    std::string errors;
    valijson::ValidationResults::Error error;
    while (results.popError(error)) {
        std::string where;
        for (const auto& part : error.context) where += part;
        errors += where + ": " + error.description + "\n";
    }
    return errors.empty() ? "invalid" : errors;
}

SheetInfo sheet_info(std::uint64_t seed, const std::string& difficulty, int count) {
    return SheetInfo{sample_header(), seed, difficulty, resolve_sections({"all"}, generator_spec()), count, {}};
}

struct TwoStudentKey {
    std::vector<SheetVariant> variants;
    std::string text;
};

TwoStudentKey two_student_key(Difficulty difficulty, std::uint64_t seed) {
    TwoStudentKey key;
    key.variants.push_back(make_variant(difficulty, derive_seed(seed, "s1"), 2, Student{"s1", "Ada Lovelace"}));
    key.variants.push_back(make_variant(difficulty, derive_seed(seed, "s2"), 2, Student{"s2", hostile_name}));
    std::ostringstream out;
    AnswerKeyWriter writer(out, sheet_info(seed, std::string(difficulty_name(difficulty)), 2));
    for (const auto& v : key.variants) writer.add(v);
    writer.finish();
    key.text = out.str();
    return key;
}

} // namespace

TEST(AnswerKeyJson, TwoStudentSheetValidatesAgainstTheSchema) {
    for (const Difficulty difficulty : all_difficulties) {
        SCOPED_TRACE(std::string(difficulty_name(difficulty)));
        const TwoStudentKey key = two_student_key(difficulty, 77);
        const json document = json::parse(key.text);
        EXPECT_EQ(schema_errors(document), "");

        EXPECT_EQ(document.at("schema"), "qtutor-answer-key");
        EXPECT_EQ(document.at("version"), 1);
        EXPECT_TRUE(document.at("generator").get<std::string>().starts_with("qtutor "));
        EXPECT_EQ(document.at("title"), "Quaternions: homework 3");
        EXPECT_EQ(document.at("seed"), "77");
        EXPECT_EQ(document.at("difficulty"), difficulty_name(difficulty));
        EXPECT_EQ(document.at("sections").size(), 14U);
        EXPECT_EQ(document.at("count_per_section"), 2);
        ASSERT_EQ(document.at("variants").size(), 2U);
        const json& second = document.at("variants")[1];
        EXPECT_EQ(second.at("student"), (json{{"id", "s2"}, {"name", hostile_name}}));
        EXPECT_EQ(second.at("seed"), std::to_string(derive_seed(77, "s2")));
        ASSERT_EQ(second.at("items").size(), 28U);
        for (std::size_t i = 0; i < 28; ++i) {
            const json& item = second.at("items")[i];
            const SolvedExercise& source = key.variants[1].items[i];
            EXPECT_EQ(item.at("number"), i + 1);
            EXPECT_EQ(item.at("id"), source.exercise.id);
            EXPECT_EQ(item.at("section"), source.exercise.section);
            EXPECT_EQ(item.at("kind"), kind_info(source.exercise.problem.kind).name);
            // The kind's points from content/sections.json.
            EXPECT_EQ(item.at("points"), generator_spec().kind_points(source.exercise.problem.kind));
            EXPECT_EQ(item.at("prompt").at("latex"), render_prompt(source.exercise, PromptSyntax::Latex));
            EXPECT_EQ(item.at("prompt").at("text"), render_prompt(source.exercise, PromptSyntax::Unicode));
        }
    }
}

TEST(AnswerKeyJson, SameInputsGiveIdenticalBytes) {
    EXPECT_EQ(two_student_key(Difficulty::Medium, 5).text, two_student_key(Difficulty::Medium, 5).text);
    EXPECT_NE(two_student_key(Difficulty::Medium, 5).text, two_student_key(Difficulty::Medium, 6).text);
}

TEST(AnswerKeyJson, BrokenDocumentsFailValidation) {
    const json good = json::parse(two_student_key(Difficulty::Easy, 3).text);
    ASSERT_EQ(schema_errors(good), "");
    const auto broken = [&](const std::string& what, const auto& change) {
        json document = good;
        change(document);
        EXPECT_NE(schema_errors(document), "") << what << " was accepted";
    };
    broken("a variant without items", [](json& d) { d["variants"][0].erase("items"); });
    broken("a number as a string", [](json& d) { d["variants"][0]["items"][0]["number"] = "1"; });
    broken("the seed as a number", [](json& d) { d["seed"] = 77; });
    broken("an unknown kind", [](json& d) { d["variants"][0]["items"][0]["kind"] = "division"; });
    broken("an unknown shape", [](json& d) { d["variants"][0]["items"][0]["answer"]["shape"] = "tensor"; });
    broken("a bad id", [](json& d) { d["variants"][1]["items"][2]["id"] = "Norm 1"; });
    broken("an extra field", [](json& d) { d["variants"][0]["items"][0]["extra"] = true; });
    broken("a missing version", [](json& d) { d.erase("version"); });
    broken("version 2", [](json& d) { d["version"] = 2; });
    broken("a quaternion of three values", [](json& d) {
        for (auto& item : d["variants"][0]["items"]) {
            if (item["answer"]["shape"] == "quaternion") {
                item["answer"]["value"].erase(0);
                return;
            }
        }
    });
    broken("components that do not fit the shape", [](json& d) { d["variants"][0]["items"][0]["check"]["components"] = 9; });
    broken("check and answer of different shapes", [](json& d) {
        json& item = d["variants"][0]["items"][1];
        item["check"]["shape"] = item["answer"]["shape"] == "scalar" ? "angle" : "scalar";
    });
    broken("-q refused for a rotation", [](json& d) {
        for (auto& item : d["variants"][0]["items"]) {
            if (item["kind"] == "rotation") item["check"]["accept_negated"] = false;
        }
    });
    broken("a student without a name", [](json& d) { d["variants"][1]["student"].erase("name"); });
}

TEST(AnswerKeyJson, OperandsReadBackToTheSameAnswer) {
    for (const Difficulty difficulty : all_difficulties) {
        const json document = json::parse(two_student_key(difficulty, 2024).text);
        for (const json& variant : document.at("variants")) {
            for (const json& item : variant.at("items")) {
                SCOPED_TRACE(std::string(difficulty_name(difficulty)) + " " + item.at("id").get<std::string>());
                const auto kind = kind_from_name(item.at("kind").get<std::string>());
                ASSERT_TRUE(kind.has_value());
                const auto operands = item.at("parameters").at("operands").get<std::vector<std::string>>();
                // What `qtutor solve KIND OPERANDS...` would compute.
                const json fresh = solution_json(solve(read_problem(*kind, operands)));
                EXPECT_EQ(fresh.at("answer"), item.at("answer")) << item.at("parameters").dump();
                EXPECT_EQ(fresh.at("steps"), item.at("steps"));
            }
        }
    }
}

TEST(AnswerKeyJson, OperandsAreWhatTheParsersRead) {
    Problem rotate;
    rotate.kind = Kind::Rotate;
    rotate.axis = Vec3{Number(1), Number(2), Number(2)};
    rotate.angle = Angle::from_degrees(Number(Rational(45, 2)));
    rotate.vector = Vec3{Number(0), Number(-1), Number(Rational(1, 2))};
    EXPECT_EQ(solve_operands(rotate), (std::vector<std::string>{"(1, 2, 2)", "45/2", "(0, -1, 1/2)"}));
    EXPECT_EQ(parse_angle("45/2").degrees, Number(Rational(45, 2)));

    Problem by_q = rotate;
    by_q.axis.reset();
    by_q.angle.reset();
    by_q.quaternions = {Quaternion{Exact::sqrt_of(2, Rational(1, 2)), Number(0), Number(0), Exact::sqrt_of(2, Rational(1, 2))}};
    EXPECT_EQ(solve_operands(by_q), (std::vector<std::string>{"[sqrt(2)/2, 0, 0, sqrt(2)/2]", "(0, -1, 1/2)"}));
    EXPECT_EQ(parse_quaternion(solve_operands(by_q)[0]), by_q.quaternions[0]);

    Problem combine;
    combine.kind = Kind::Combine;
    combine.scalars = {Number(3), Number(-2)};
    combine.quaternions = {Quaternion{Number(1), Number(0), Number(2), Number(-3)}, Quaternion{Exact::sqrt_of(6, Rational(1, 6)), Number(0), Number(0), Number(0)}};
    EXPECT_EQ(solve_operands(combine), (std::vector<std::string>{"3", "[1, 0, 2, -3]", "-2", "[1/sqrt(6), 0, 0, 0]"}));
    EXPECT_EQ(parse_quaternion("[1/sqrt(6), 0, 0, 0]"), combine.quaternions[1]);
}

TEST(AnswerKeyJson, CheckSaysWhatTheCheckerNeeds) {
    const json document = json::parse(two_student_key(Difficulty::Hard, 11).text);
    std::set<std::string> shapes;
    for (const json& item : document.at("variants")[0].at("items")) {
        const json& check = item.at("check");
        const std::string shape = item.at("answer").at("shape");
        shapes.insert(shape);
        EXPECT_EQ(check.at("shape"), shape);
        const std::size_t components = shape == "scalar" || shape == "angle" ? 1 : shape == "vector" ? 3 : shape == "matrix" ? 9 : 4;
        EXPECT_EQ(check.at("components"), components) << shape;
        const std::string kind = item.at("kind");
        EXPECT_EQ(check.at("accept_negated"), kind == "rotation" || kind == "exp") << kind;
        EXPECT_EQ(check.at("tolerance").at("significant_figures"), 3);
        // One rule for exact and decimal answers alike: no absolute tolerance by default,
        // degrees only for an angle, and the rule in words.
        const json& tolerance = check.at("tolerance");
        EXPECT_FALSE(tolerance.contains("absolute")) << item.at("id");
        EXPECT_EQ(tolerance.contains("degrees"), shape == "angle") << item.at("id");
        EXPECT_FALSE(tolerance.at("rule").get<std::string>().empty()) << item.at("id");
        if (shape == "angle") {
            EXPECT_EQ(tolerance.at("degrees"), 0.1);
        }
    }
    EXPECT_EQ(shapes, (std::set<std::string>{"scalar", "angle", "quaternion", "vector", "matrix", "parts"}));
}

TEST(AnswerKeyJson, SixtyFourBitSeedsAndEmptySheetsStayExact) {
    const std::uint64_t seed = std::numeric_limits<std::uint64_t>::max();
    std::ostringstream out;
    AnswerKeyWriter writer(out, sheet_info(seed, "easy", 1));
    writer.finish();
    writer.finish(); // a second call adds nothing
    const json document = json::parse(out.str());
    EXPECT_EQ(document.at("seed"), "18446744073709551615");
    EXPECT_EQ(document.at("variants"), json::array());
    EXPECT_EQ(schema_errors(document), "");
    EXPECT_THROW(writer.add(SheetVariant{}), std::logic_error);
}

TEST(AnswerKeyJson, VariantWithoutStudentHasNullStudent) {
    std::ostringstream out;
    AnswerKeyWriter writer(out, sheet_info(9, "medium", 1));
    writer.add(make_variant(Difficulty::Medium, 9, 1));
    writer.finish();
    const json document = json::parse(out.str());
    EXPECT_TRUE(document.at("variants")[0].at("student").is_null());
    EXPECT_EQ(schema_errors(document), "");
    // Each variant is written as it comes: the text starts with the sheet's fields.
    EXPECT_TRUE(out.str().starts_with("{\n  \"schema\": \"qtutor-answer-key\",\n  \"version\": 1,\n")) << out.str().substr(0, 100);
}

TEST(AnswerKeyJson, BytesThatAreNotUtf8AreReplaced) {
    std::ostringstream out;
    SheetInfo info = sheet_info(1, "easy", 1);
    info.header.title = "Caf\xe9";
    AnswerKeyWriter writer(out, info);
    writer.add(make_variant(Difficulty::Easy, 1, 1, Student{"x\xff", "Jos\xe9"}, {"norm"}));
    writer.finish();
    const json document = json::parse(out.str());
    EXPECT_EQ(document.at("title"), "Caf\uFFFD");
    EXPECT_EQ(document.at("variants")[0].at("student").at("name"), "Jos\uFFFD");
}
