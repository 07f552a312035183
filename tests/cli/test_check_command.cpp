// `qtutor check` as a student or teacher runs it: the real binary on keys that
// `qtutor sheet` wrote and on small keys written by hand.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/catalog/mistake_catalog.hpp"
#include "support/answer_key_fixture.hpp"
#include "support/answer_text.hpp"
#include "support/run_process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace qtutor;
using namespace qtutor::testing;

namespace {

ProcessResult check(std::vector<std::string> args) {
    args.insert(args.begin(), "check");
    return run_process(QTUTOR_BINARY, args);
}

std::string contains_message(const std::string& text, const std::string& part) {
    return text.find(part) == std::string::npos ? "'" + part + "' not in:\n" + text : "";
}

#define EXPECT_CONTAINS(text, part) EXPECT_EQ(contains_message((text), (part)), "")

std::string quaternion_text(const Quaternion& q) { return answer_text(AnswerShape::Quaternion, {q.w, q.x, q.y, q.z}); }

// ASCII minus signs as the Unicode printer writes them: "[-38, 58]" → "[−38, 58]".
std::string unicode_minus(const std::string& text) {
    std::string out;
    for (const char c : text) out += c == '-' ? std::string("\u2212") : std::string(1, c);
    return out;
}

// A key of one anonymous sheet with two products (seed 11).
struct ProductKey {
    fs::path key;
    Problem problem;
    Answer answer;
};

const ProductKey& product_key() {
    static const ProductKey k = [] {
        ProductKey p;
        p.key = make_key(fresh_folder("check-product"), {"--sections", "product", "--seed", "11"});
        p.problem = item_problem(key_item(p.key, "product-1"));
        p.answer = solve(p.problem).answer;
        return p;
    }();
    return k;
}

} // namespace

TEST(CheckCommand, ExitStatusFollowsTheVerdict) {
    const ProductKey& k = product_key();
    const std::string key = k.key.string();
    const std::string right = answer_text(AnswerShape::Quaternion, k.answer.values);

    const auto correct = check({"--key", key, "--item", "product-1", "--answer", right});
    EXPECT_EQ(correct.status, 0) << correct.out << correct.err;
    EXPECT_CONTAINS(correct.out, "Verdict: correct\n");
    EXPECT_CONTAINS(correct.out, "Score: 4/4 (1)\n");
    EXPECT_CONTAINS(correct.out, "Read as: q\u2081q\u2082 = ");
    EXPECT_EQ(correct.err, "");

    // One component off: three of four right.
    std::vector<Number> one_off = k.answer.values;
    one_off[2] = one_off[2] + Number(1);
    const auto partial = check({"--key", key, "--item", "product-1", "--answer", answer_text(AnswerShape::Quaternion, one_off)});
    EXPECT_EQ(partial.status, 1);
    EXPECT_CONTAINS(partial.out, "Verdict: partially correct\n");
    EXPECT_CONTAINS(partial.out, "Score: 3/4 (0.75)\n");
    EXPECT_CONTAINS(partial.out, "Components: w \u2713, x \u2713, y \u2717, z \u2713\n");

    std::vector<Number> all_off;
    for (const auto& v : k.answer.values) all_off.push_back(v + Number(1000));
    const auto wrong = check({"--key", key, "--item", "product-1", "--answer", answer_text(AnswerShape::Quaternion, all_off)});
    EXPECT_EQ(wrong.status, 1);
    EXPECT_CONTAINS(wrong.out, "Verdict: incorrect\n");
    EXPECT_CONTAINS(wrong.out, "Score: 0/4 (0)\n");

    // Unreadable: the reader's message and a caret under where reading stopped.
    const auto invalid = check({"--key", key, "--item", "product-1", "--answer", "[1, 2, 3"});
    EXPECT_EQ(invalid.status, 2);
    EXPECT_EQ(invalid.out, "");
    EXPECT_EQ(invalid.err, "qtutor: error: the answer cannot be read: expected ']' to close the bracket\n"
                           "  [1, 2, 3\n"
                           "          ^\n");
}

TEST(CheckCommand, TheCaretStandsRightAfterACombiningMark) {
    // The label q̃ is three bytes but one column (U+0303 sits on the q): the caret
    // stands right after the 3, where reading stopped, not a column further.
    const auto r = check({"--key", product_key().key.string(), "--item", "product-1", "--answer", "q\u0303 = [1, 2, 3"});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "qtutor: error: the answer cannot be read: expected ']' to close the bracket\n"
                     "  q\u0303 = [1, 2, 3\n"
                     "              ^\n");
}

TEST(CheckCommand, TheProductInTheWrongOrderIsNamed) {
    const ProductKey& k = product_key();
    const Quaternion& q1 = k.problem.quaternions.at(0);
    const Quaternion& q2 = k.problem.quaternions.at(1);
    const Quaternion reversed = q2 * q1;
    ASSERT_NE(reversed, q1 * q2) << "the drawn factors commute";
    const std::string text = quaternion_text(reversed);
    const auto r = check({"--key", k.key.string(), "--item", "product-1", "--answer", text});
    EXPECT_EQ(r.status, 1) << r.err;
    // q₂q₁ has q₁q₂'s real part: w is right, the vector part (cross product reversed) is
    // not; w is right by the mistake's own rule, so it earns nothing.
    EXPECT_CONTAINS(r.out, "Read as: q\u2081q\u2082 = " + unicode_minus(text));
    EXPECT_CONTAINS(r.out, "Verdict: incorrect\nScore: 0/4 (0)\nComponents: w \u2713 (no credit), x \u2717");
    EXPECT_CONTAINS(r.out, "Note: No credit for what the mistake gets right\n");
    EXPECT_CONTAINS(r.out, "Mistake: Product in the wrong order\n");
    EXPECT_CONTAINS(r.out, "  This is q\u2082q\u2081, not q\u2081q\u2082.");
}

TEST(CheckCommand, MinusQIsAcceptedForARotation) {
    const fs::path key = make_key(fresh_folder("check-rotation"), {"--sections", "rotation", "--seed", "5"});
    const Answer answer = solve(item_problem(key_item(key, "rotation-1"))).answer;
    std::vector<Number> negated;
    for (const auto& v : answer.values) negated.push_back(-v);
    const auto r = check({"--key", key.string(), "--item", "rotation-1", "--answer", answer_text(AnswerShape::Quaternion, negated)});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_CONTAINS(r.out, "Verdict: correct\n");
    EXPECT_CONTAINS(r.out, "Note: The same rotation, negated\n");
    EXPECT_CONTAINS(r.out, "  This is \u2212q, which is the same rotation as q");
    // In decimals to three figures, too.
    const auto decimals =
        check({"--key", key.string(), "--item", "rotation-1", "--answer", answer_text(AnswerShape::Quaternion, negated, 3)});
    EXPECT_EQ(decimals.status, 0) << decimals.out;
}

TEST(CheckCommand, ShowStepsAddsTheWorkedSolution) {
    const ProductKey& k = product_key();
    const auto r = check({"--key", k.key.string(), "--item", "product-1", "--answer", "[1, 1, 1, 1]", "--show-steps"});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.out, "Components: w \u2717, x \u2717, y \u2717, z \u2717\n\nProduct of two quaternions");
    EXPECT_CONTAINS(r.out, "\nProduct of two quaternions (section 5.c)\n");
    EXPECT_CONTAINS(r.out, "1. Product of two quaternions from their real and vector parts\n");
    EXPECT_CONTAINS(r.out, "Answer: q\u2081q\u2082 = " + unicode_minus(answer_text(AnswerShape::Quaternion, k.answer.values)));
    const auto plain = check({"--key", k.key.string(), "--item", "product-1", "--answer", "[1, 1, 1, 1]"});
    EXPECT_EQ(plain.out.find("Answer:"), std::string::npos);
}

TEST(CheckCommand, JsonHasTheVerdictTheReadingAndTheMistake) {
    const fs::path key = write_text(fresh_folder("check-json") / "key.json", hand_written_key());
    const auto r = check({"--key", key.string(), "--item", "product-1", "--answer", "4 + 7i + 4j + 3k", "--format", "json"});
    EXPECT_EQ(r.status, 1) << r.err;
    const json j = json::parse(r.out);
    // w and y of [4, 3, 4, 7] are right, but by the wrong order's rule: no credit.
    EXPECT_EQ(j["verdict"], "incorrect");
    EXPECT_DOUBLE_EQ(j["score"].get<double>(), 0);
    EXPECT_EQ(j["components"], json::parse(R"([{"name": "w", "correct": true, "credited": false},
                                                {"name": "x", "correct": false, "credited": false},
                                                {"name": "y", "correct": true, "credited": false},
                                                {"name": "z", "correct": false, "credited": false}])"));
    EXPECT_EQ(j["mistake"]["key"], "product.order");
    EXPECT_EQ(j["mistake"]["name"], "Product in the wrong order");
    EXPECT_EQ(j["mistake"]["feedback"], std::string(mistake_text("product.order").feedback));
    EXPECT_EQ(j["notes"].size(), 1u);
    EXPECT_EQ(j["notes"][0]["key"], "mistake_no_credit");
    EXPECT_EQ(j["read"]["text"], "q\u2081q\u2082 = [4, 7, 4, 3]");
    EXPECT_EQ(j["read"]["value"], json::parse("[4.0, 7.0, 4.0, 3.0]"));
    EXPECT_EQ(j["item"], "product-1");
    EXPECT_EQ(j["student"], nullptr);
    EXPECT_FALSE(j.contains("message"));
    EXPECT_FALSE(j.contains("solution"));

    const auto steps = check({"--key", key.string(), "--item", "product-1", "--answer", "[4,3,4,7]", "--format", "json",
                              "--show-steps"});
    EXPECT_EQ(steps.status, 0);
    const json s = json::parse(steps.out);
    EXPECT_EQ(s["verdict"], "correct");
    EXPECT_EQ(s["solution"]["answer"]["value"], json::parse("[4.0, 3.0, 4.0, 7.0]"));
    EXPECT_FALSE(s["solution"]["steps"].empty());

    const auto invalid = check({"--key", key.string(), "--item", "product-1", "--answer", "[4, 3, 4", "--format", "json"});
    EXPECT_EQ(invalid.status, 2);
    EXPECT_EQ(invalid.err, "");
    const json i = json::parse(invalid.out);
    EXPECT_EQ(i["verdict"], "invalid");
    EXPECT_EQ(i["message"], "expected ']' to close the bracket");
    EXPECT_EQ(i["position"], 8);
    EXPECT_EQ(i["read"], nullptr);
    EXPECT_EQ(i["mistake"], nullptr);
}

TEST(CheckCommand, StudentIsRequiredWhenTheKeyHasSeveral) {
    const fs::path folder = fresh_folder("check-students");
    const fs::path roster = write_text(folder / "roster.csv", "id,name\ns1,Ana\ns2,Wei\n");
    const fs::path key = make_key(folder / "sheet", {"--students", roster.string(), "--sections", "norm", "--count", "1"});

    const auto missing = check({"--key", key.string(), "--item", "norm-1", "--answer", "3"});
    EXPECT_EQ(missing.status, 2);
    EXPECT_EQ(missing.err, "qtutor: error: " + key.string() + " has 2 students: name one with --student (s1, s2)\n");

    const auto unknown = check({"--key", key.string(), "--student", "s3", "--item", "norm-1", "--answer", "3"});
    EXPECT_EQ(unknown.status, 2);
    EXPECT_EQ(unknown.err, "qtutor: error: " + key.string() + " has no student 's3' (students: s1, s2)\n");

    // Each student is checked against their own variant.
    for (const std::string student : {"s1", "s2"}) {
        const Answer answer = solve(item_problem(key_item(key, "norm-1", student))).answer;
        const auto r = check({"--key", key.string(), "--student", student, "--item", "norm-1", "--answer",
                              answer_text(answer.shape, answer.values)});
        EXPECT_EQ(r.status, 0) << student << ": " << r.out << r.err;
    }

    const auto item = check({"--key", key.string(), "--student", "s1", "--item", "norm-9", "--answer", "3"});
    EXPECT_EQ(item.status, 2);
    EXPECT_CONTAINS(item.err, "has no item 'norm-9' for student s1 (items: norm-1)\n");

    // A key without a roster has no students to name.
    const fs::path anonymous = write_text(folder / "anonymous.json", hand_written_key());
    const auto named = check({"--key", anonymous.string(), "--student", "s1", "--item", "product-1", "--answer", "1"});
    EXPECT_EQ(named.status, 2);
    EXPECT_CONTAINS(named.err, "has no students (its sheet was made without a roster): leave out --student\n");
}

TEST(CheckCommand, BadKeysAreOneLineAndExitStatus2) {
    const fs::path folder = fresh_folder("check-bad-keys");
    const std::string good = hand_written_key();
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string text = good;
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return text.replace(at, from.size(), to);
    };
    struct Case {
        std::string name;
        std::string text;
        std::string message;
    };
    const std::vector<Case> cases{
        {"not-json", "this is not JSON\n", "not valid JSON: parse error at line 1, column 2"},
        {"empty", "", "not valid JSON: parse error at line 1, column 1"},
        {"truncated", good.substr(0, good.size() / 2), ": not valid JSON: parse error at line"},
        {"array", "[1, 2, 3]", "expected an object (an answer key), found an array"},
        {"other-json", R"({"name": "package", "version": "1.0"})", "not a qtutor answer key: no \"schema\""},
        {"version", replaced("\"version\": 1", "\"version\": 2"), "version: 2 is not supported (this qtutor reads version 1)"},
        {"variants-type", replaced("\"variants\": [", "\"variants\": 3, \"x\": ["), "variants: expected an array of variants"},
        {"points-type", replaced("\"points\": 2", "\"points\": \"two\""), "variants[0].items[0].points: expected an integer, found a string"},
        {"points-absurd", replaced("\"points\": 2", "\"points\": 1e300"), "variants[0].items[0].points: expected an integer, found a number"},
        {"kind", replaced("\"kind\": \"product\"", "\"kind\": \"frobnicate\""), "variants[0].items[0].kind: unknown kind 'frobnicate'"},
        {"operand", replaced("[3,1,2,1]", "[3,1,2"), "variants[0].items[0].parameters.operands: cannot be read back: operand 2 (Q2): expected ']'"},
        {"figures", replaced("\"significant_figures\": 3", "\"significant_figures\": 400"), "variants[0].items[0].check.tolerance.significant_figures: 400 is out of range (1 to 17)"},
        {"edited-value", replaced("\"value\": [4, 3, 4, 7]", "\"value\": [4, 3, 5, 7]"), "variants[0].items[0].answer.value[2]: the stored answer 5 differs from a fresh solve of the operands (4): the key was edited or comes from another version of qtutor"},
        {"edited-exact", replaced("\"exact\": [\"4\", \"3\"", "\"exact\": [\"4\", \"1/3\""), "variants[0].items[0].answer.exact[1]: the stored answer '1/3' differs from a fresh solve of the operands (3)"},
        {"deep", "{\"schema\": " + std::string(100000, '[') + std::string(100000, ']') + "}", "deep.json: schema[0][0]…: nested deeper than 64 levels"},
        {"shape", replaced("\"components\": 4", "\"components\": 3"), "variants[0].items[0].check.components: 3 does not fit the shape quaternion (4)"},
        // Answers come from the operands and the kind: a negated product is wrong whatever the key says.
        {"accept-negated", replaced("\"accept_negated\": false", "\"accept_negated\": true"), "variants[0].items[0].check.accept_negated: true differs from the kind product, which does not accept a negated answer: the key was edited"},
    };
    for (const auto& c : cases) {
        const fs::path key = write_text(folder / (c.name + ".json"), c.text);
        const auto r = check({"--key", key.string(), "--item", "product-1", "--answer", "[4, 3, 4, 7]"});
        EXPECT_EQ(r.status, 2) << c.name << ": " << r.out;
        EXPECT_EQ(line_count(r.err), 1) << c.name << ": " << r.err;
        EXPECT_EQ(r.err.rfind("qtutor: error: " + key.string() + ": ", 0), 0U) << c.name << ": " << r.err;
        EXPECT_CONTAINS(r.err, c.message);
        EXPECT_EQ(r.out, "") << c.name;
    }
    // A cut-short key says where it was cut.
    const auto cut = check({"--key", (folder / "truncated.json").string(), "--item", "product-1", "--answer", "1"});
    EXPECT_CONTAINS(cut.err, "truncated.json: variants[0].items[0]");
    EXPECT_CONTAINS(cut.err, "unexpected end of input");
    // The untouched key is fine.
    const fs::path key = write_text(folder / "good.json", good);
    EXPECT_EQ(check({"--key", key.string(), "--item", "product-1", "--answer", "[4, 3, 4, 7]"}).status, 0);
    const auto absent = check({"--key", (folder / "absent.json").string(), "--item", "product-1", "--answer", "1"});
    EXPECT_EQ(absent.status, 2);
    EXPECT_EQ(absent.err, "qtutor: error: " + (folder / "absent.json").string() + ": no such file\n");
}

TEST(CheckCommand, AKeyFromSheetIsAcceptedForEveryKind) {
    // Every item of every kind reads back, solves to its stored answer and accepts that answer.
    const fs::path key = make_key(fresh_folder("check-all"), {"--sections", "all", "--seed", "3", "--difficulty", "hard"});
    const json j = json::parse(read_text(key));
    for (const auto& item : j["variants"][0]["items"]) {
        const Answer answer = solve(item_problem(item)).answer;
        const std::string id = item["id"].get<std::string>();
        const auto r = check({"--key", key.string(), "--item", id, "--answer", answer_text(answer.shape, answer.values)});
        EXPECT_EQ(r.status, 0) << id << ": " << r.out << r.err;
    }
}

// √2/2 to 38 decimals: read exactly (no 64-bit limit, no double), shown digit for
// digit as typed, trailing zero included, and correct by the significant-figures rule.
TEST(CheckCommand, ALongDecimalIsReadExactlyAndShownAsTyped) {
    const fs::path key =
        make_key(fresh_folder("check-long-decimal"), {"--sections", "rotation", "--seed", "3", "--count", "6"});
    ASSERT_EQ(key_item(key, "rotation-1")["answer"]["exact"], json::parse(R"(["sqrt(2)/2", "-sqrt(6)/6", "-sqrt(6)/6", "sqrt(6)/6"])"));
    const std::string root_half = "0.70710678118654752440084436210484903928";
    const auto r = check({"--key", key.string(), "--item", "rotation-1", "--answer", "[" + root_half + ", -0.408, -0.40820, 0.408]"});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_CONTAINS(r.out, "Read as: q = [" + root_half + ", \u22120.408, \u22120.40820, 0.408]\n");
    EXPECT_CONTAINS(r.out, "Verdict: correct\n");
    // Off in the 2nd significant figure: wrong, however many digits follow.
    const auto wrong = check({"--key", key.string(), "--item", "rotation-1", "--answer", "[0.71710678118654752440084436210484903928, -0.408, -0.408, 0.408]"});
    EXPECT_EQ(wrong.status, 1) << wrong.out;
}

// A teacher's own rules for the whole sheet (--significant-figures, --angle-tolerance):
// every item of the key carries them, the worksheet states them, and check judges by them.
TEST(CheckCommand, TheSheetsOwnToleranceIsInEveryItemOnTheWorksheetAndInTheVerdicts) {
    const fs::path folder = fresh_folder("check-sheet-rules");
    const std::vector<std::string> sheet_args{"--sections", "length,angle", "--count", "1", "--seed", "5"};
    std::vector<std::string> strict = sheet_args;
    strict.insert(strict.end(), {"--significant-figures", "5", "--angle-tolerance", "0.5"});
    const fs::path key = make_key(folder / "strict", strict);
    const fs::path usual = make_key(folder / "usual", sheet_args);
    const json strict_key = json::parse(read_text(key)); // kept: the loop reads into it
    for (const auto& item : strict_key["variants"][0]["items"]) {
        EXPECT_EQ(item["check"]["tolerance"]["significant_figures"], 5) << item["id"];
        if (item["kind"] == "angle") {
            EXPECT_EQ(item["check"]["tolerance"]["degrees"], 0.5) << item["id"];
        }
    }
    // The length √N to 3 and to 5 significant figures.
    const json length = key_item(key, "norm-1");
    const double value = length["answer"]["value"].get<double>();
    ASSERT_NE(fmt::format("{:.3g}", value), fmt::format("{:.5g}", value)) << "a length that is not a short decimal";
    EXPECT_EQ(check({"--key", usual.string(), "--item", "norm-1", "--answer", fmt::format("{:.3g}", value)}).status, 0);
    const auto three = check({"--key", key.string(), "--item", "norm-1", "--answer", fmt::format("{:.3g}", value)});
    EXPECT_EQ(three.status, 1) << three.out;
    EXPECT_CONTAINS(three.out, "significant figures");
    EXPECT_EQ(check({"--key", key.string(), "--item", "norm-1", "--answer", fmt::format("{:.5g}", value)}).status, 0);
    // An angle 0.3° off: right within 0.5°, wrong within the usual 0.1°.
    const double degrees = key_item(key, "angle-1")["answer"]["value"].get<double>() + 0.3;
    const std::string off = fmt::format("{:.2f}", degrees);
    EXPECT_EQ(check({"--key", key.string(), "--item", "angle-1", "--answer", off}).status, 0) << off;
    EXPECT_EQ(check({"--key", usual.string(), "--item", "angle-1", "--answer", off}).status, 1) << off;
    // The worksheet says so.
    const auto r = run_process(QTUTOR_BINARY, [&] {
        std::vector<std::string> args{"sheet", "--formats", "md", "--quiet", "--out", (folder / "md").string()};
        args.insert(args.end(), strict.begin(), strict.end());
        return args;
    }());
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string worksheet = read_text(folder / "md" / "worksheet.md");
    EXPECT_CONTAINS(worksheet, "decimals to 5 significant figures");
    EXPECT_CONTAINS(worksheet, "within 0.5 of a degree");
    // Out of range: one line, exit 2, nothing written.
    for (const auto& [option, bad] : {std::pair{"--significant-figures", "0"}, std::pair{"--angle-tolerance", "6"}}) {
        const auto refused = run_process(QTUTOR_BINARY, {"sheet", "--formats", "json", "--out", (folder / "bad").string(), option, bad});
        EXPECT_EQ(refused.status, 2) << option;
        EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
        EXPECT_FALSE(fs::exists(folder / "bad")) << option;
    }
}
