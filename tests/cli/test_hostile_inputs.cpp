// Hostile input to the readers of outside input: answer keys that are cut
// short, nested without end, of wrong types at every level, with absurd
// numbers, duplicated members or huge strings (read in-process, and through
// `qtutor check` and `qtutor grade`: one line, exit status 2, nothing
// written), and `qtutor solve` numbers at and beyond the exact range (computed
// exactly or refused, never wrong).
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "qtutor/cli/roster.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/render/key/answer_key_reader.hpp"
#include "support/answer_key_fixture.hpp"
#include "support/run_process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace qtutor;
using namespace qtutor::testing;

namespace {

std::string contains_message(const std::string& text, const std::string& part) {
    return text.find(part) == std::string::npos ? "'" + part + "' not in:\n" + text : "";
}

#define EXPECT_CONTAINS(text, part) EXPECT_EQ(contains_message((text), (part)), "")

// What read_answer_key says about the text: "" when it reads it, else the Error's message.
std::string key_error(const std::string& text) {
    std::istringstream in(text);
    try {
        (void)read_answer_key(in, "key.json");
        return "";
    } catch (const Error& e) {
        return e.what();
    }
}

// The hand-written key (Example 5.c.1, q₁q₂ = [4, 3, 4, 7]) as JSON.
json good_key() { return json::parse(hand_written_key()); }

// Every value of the document with its path as the reader's messages write it.
void each_value(const json& j, const std::string& path, const std::function<void(const std::string&, const json&)>& f) {
    f(path, j);
    if (j.is_object()) {
        for (const auto& [k, v] : j.items()) each_value(v, path.empty() ? k : path + "." + k, f);
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i) each_value(j[i], path + "[" + std::to_string(i) + "]", f);
    }
}

// The document with the value at `path` replaced.
json replaced(const json& j, const std::string& path, const std::string& at, const json& value) {
    if (at == path) return value;
    json out = j;
    if (j.is_object()) {
        for (auto& [k, v] : out.items()) v = replaced(v, path, at.empty() ? k : at + "." + k, value);
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i) out[i] = replaced(j[i], path, at + "[" + std::to_string(i) + "]", value);
    }
    return out;
}

// The document as text, with the first member of the object at `path` written twice.
std::string with_duplicate(const json& j, const std::string& path, const std::string& at = "") {
    if (j.is_object()) {
        std::string out = "{";
        bool first = true;
        for (const auto& [k, v] : j.items()) {
            const std::string member = json(k).dump() + ":" + with_duplicate(v, path, at.empty() ? k : at + "." + k);
            if (first && at == path) out += member + ",";
            out += (first ? "" : ",") + member;
            first = false;
        }
        return out + "}";
    }
    if (j.is_array()) {
        std::string out = "[";
        for (std::size_t i = 0; i < j.size(); ++i) {
            out += (i == 0 ? "" : ",") + with_duplicate(j[i], path, at + "[" + std::to_string(i) + "]");
        }
        return out + "]";
    }
    return j.dump();
}

ProcessResult qtutor_run(const std::string& command, std::vector<std::string> args) {
    args.insert(args.begin(), command);
    return run_process(QTUTOR_BINARY, args);
}

} // namespace

TEST(HostileKeys, EveryCutOfTheKeyIsRefused) {
    const std::string text = good_key().dump();
    ASSERT_EQ(key_error(text), "");
    for (std::size_t n = 0; n < text.size(); ++n) {
        const std::string message = key_error(text.substr(0, n));
        EXPECT_EQ(message.rfind("key.json: ", 0), 0U) << n << ": " << message;
    }
}

TEST(HostileKeys, AWrongTypeAtEveryLevelIsRefusedWithItsPath) {
    const json key = good_key();
    const std::vector<json> values{nullptr, true, 7, 0.5, "x", json::array(), json::object()};
    int cases = 0;
    each_value(key, "", [&](const std::string& path, const json& original) {
        if (path.empty()) return;
        for (const json& value : values) {
            // Another type (a float where an integer is, too); null stays allowed for the student.
            const bool same = value.type() == original.type() ||
                              (original.is_number_float() && value.is_number()) ||
                              (original.is_number_unsigned() && value.is_number_integer());
            if (same) continue;
            ++cases;
            const std::string message = key_error(replaced(key, path, "", value).dump());
            EXPECT_EQ(message.rfind("key.json: ", 0), 0U) << path << " = " << value.dump() << ": " << message;
            EXPECT_CONTAINS(message, path);
        }
    });
    EXPECT_GT(cases, 150);
}

TEST(HostileKeys, ADuplicatedMemberIsRefused) {
    const json key = good_key();
    each_value(key, "", [&](const std::string& path, const json& v) {
        if (!v.is_object() || v.empty()) return;
        const std::string message = key_error(with_duplicate(key, path));
        EXPECT_CONTAINS(message, "a second member of this name in the same object");
        EXPECT_CONTAINS(message, path);
    });
    // "points": 2, "points": 3 is not quietly the last.
    std::string text = hand_written_key();
    text.replace(text.find("\"points\": 2"), 11, "\"points\": 2, \"points\": 3");
    EXPECT_EQ(key_error(text), "key.json: variants[0].items[0].points: a second member of this name in the same object");
}

TEST(HostileKeys, DeepNestingIsRefusedAnywhere) {
    const std::string deep_array = std::string(100000, '[') + std::string(100000, ']');
    std::string deep_object;
    for (int i = 0; i < 100000; ++i) deep_object += "{\"a\":";
    deep_object += "1" + std::string(100000, '}');
    const std::string good = hand_written_key();
    for (const std::string& deep : {deep_array, deep_object}) {
        // A member of the root that is skipped, a student, an item's answer and its check.
        for (const std::string& at : {std::string("\"version\": 1"), std::string("\"value\": [4, 3, 4, 7]"),
                                      std::string("\"student\": null"), std::string("\"significant_figures\": 3")}) {
            std::string text = good;
            const std::string name = at == "\"version\": 1" ? at + ", \"generator\"" : at.substr(0, at.find(':'));
            text.replace(text.find(at), at.size(), name + ": " + deep);
            EXPECT_CONTAINS(key_error(text), "nested deeper than 64 levels");
        }
        // Where the root's own scalars are, the type is wrong before the depth is.
        std::string title = good;
        title.replace(title.find("\"Hand-written\""), 14, deep);
        EXPECT_CONTAINS(key_error(title), "key.json: title: expected a string, found an");
        // In a part that is skipped ("steps"), and as the whole document.
        std::string steps = good;
        steps.replace(steps.find("\"points\""), 0, "\"steps\": " + deep + ", ");
        EXPECT_CONTAINS(key_error(steps), "nested deeper than 64 levels");
        EXPECT_NE(key_error(deep), "");
    }
}

TEST(HostileKeys, AbsurdNumbersAndSizesAreRefused) {
    const std::string good = hand_written_key();
    auto with = [&](const std::string& from, const std::string& to) {
        std::string text = good;
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return text.replace(at, from.size(), to);
    };
    const std::string item = "key.json: variants[0].items[0].";
    struct Case {
        std::string text;
        std::string message;
    };
    const std::vector<Case> cases{
        {with("\"points\": 2", "\"points\": 1e400"), "not valid JSON: number overflow parsing '1e400'"},
        {with("\"points\": 2", "\"points\": -1e400"), "number overflow parsing '-1e400'"},
        {with("\"points\": 2", "\"points\": 18446744073709551615"), item + "points: 18446744073709551615 is out of range (0 to 1000)"},
        {with("\"points\": 2", "\"points\": 18446744073709551616"), item + "points: expected an integer, found a number"},
        {with("\"points\": 2", "\"points\": -9223372036854775808"), item + "points: -9223372036854775808 is out of range (0 to 1000)"},
        {with("\"number\": 1", "\"number\": 99999999999999999999999999"), item + "number: expected an integer, found a number"},
        {with("\"components\": 4", "\"components\": 4000000000"), item + "check.components: 4000000000 is out of range (1 to 9)"},
        {with("\"significant_figures\": 3", "\"significant_figures\": -0"), item + "check.tolerance.significant_figures: 0 is out of range (1 to 17)"},
        {with("\"significant_figures\": 3", "\"significant_figures\": 3, \"absolute\": 1e300"), item + "check.tolerance.absolute: 1e+300 is out of range"},
        {with("\"significant_figures\": 3", "\"significant_figures\": 3, \"absolute\": -0.0"), item + "check.tolerance.absolute: -0.0 is out of range"},
        {with("\"significant_figures\": 3", "\"significant_figures\": 3, \"degrees\": 90"), item + "check.tolerance.degrees: 90 is out of range (above 0, at most 5)"},
        {with("\"significant_figures\": 3", "\"significant_figures\": 3, \"degrees\": \"0.1\""), item + "check.tolerance.degrees: expected a number, found a string"},
        {with("\"version\": 1", "\"version\": 1.0000000000000002"), "key.json: version: 1.0000000000000002 is not supported"},
        {with("\"value\": [4, 3, 4, 7]", "\"value\": [4, 3, 4, 1e308]"), item + "answer.value[3]: the stored answer 1e+308 differs"},
        {with("\"value\": [4, 3, 4, 7]", "\"value\": [4, 3, 4, 7.000001]"), item + "answer.value[3]: the stored answer 7.000001 differs"},
        // Long numbers are read exactly and compared with a fresh solve; the key's length limits refuse the absurd.
        {with("\"exact\": [\"4\", \"3\", \"4\", \"7\"]", "\"exact\": [\"4\", \"3\", \"4\", \"99999999999999999999\"]"), item + "answer.exact[3]: the stored answer '99999999999999999999' differs from a fresh solve of the operands (7)"},
        {with("\"exact\": [\"4\", \"3\", \"4\", \"7\"]", "\"exact\": [\"4\", \"3\", \"4\", \"sqrt(99999999999999999)\"]"), item + "answer.exact[3]: the stored answer 'sqrt(99999999999999999)' differs"},
        {with("\"exact\": [\"4\", \"3\", \"4\", \"7\"]", "\"exact\": [\"4\", \"3\", \"4\", \"" + std::string(10'001, '9') + "\"]"), item + "answer.exact[3]: expected a string of at most 500 bytes"},
        {with("[2,1,0,1]", "[sqrt(9223372036854775807),1,0,1]"), item + "answer.value[0]: the stored answer 4 differs from a fresh solve of the operands (9111001498)"},
        {with("[2,1,0,1]", "[" + std::string(10'001, '9') + ",1,0,1]"), item + "parameters.operands[0]: longer than 500 bytes"},
        // Sizes that would take gigabytes or minutes.
        {with("\"Hand-written\"", json(std::string(10'000'000, 't')).dump()), "key.json: title: longer than 1000 bytes"},
        {with("\"[3,1,2,1]\"", json("[3,1,2,1" + std::string(10'000'000, ' ') + "]").dump()), item + "parameters.operands[1]: longer than 500 bytes"},
        {with("\"id\": \"product-1\"", "\"id\": " + json(std::string(1'000'000, 'p')).dump()), item + "id: longer than 200 bytes"},
    };
    for (const auto& c : cases) EXPECT_CONTAINS(key_error(c.text), c.message);

    // One item of 20,000 values, and a variant of more items than any sheet has.
    std::string zeros = "0";
    for (int i = 1; i < 20000; ++i) zeros += ",0";
    EXPECT_CONTAINS(key_error(with("\"value\": [4, 3, 4, 7]", "\"value\": [" + zeros + "]")),
                    "too large for an item of an answer key");
    const json key = good_key();
    json many = key;
    json& items = many["variants"][0]["items"];
    for (int i = 2; i <= 10001; ++i) {
        json copy = key["variants"][0]["items"][0];
        copy["id"] = "product-" + std::to_string(i);
        items.push_back(copy);
    }
    EXPECT_EQ(key_error(many.dump()), "key.json: variants[0].items[10000]: more than 10000 items in a variant");
    // A huge string where the key is skipped is read and forgotten.
    EXPECT_EQ(key_error(with("\"points\"", "\"notes\": [" + json(std::string(10'000'000, 'n')).dump() + "], \"points\"")), "");
}

TEST(HostileKeys, CheckAndGradeRefuseThemInOneLineAndWriteNothing) {
    const fs::path folder = fresh_folder("hostile-keys");
    const std::string good = hand_written_key();
    auto with = [&](const std::string& from, const std::string& to) {
        std::string text = good;
        return text.replace(text.find(from), from.size(), to);
    };
    const std::vector<std::pair<std::string, std::string>> keys{
        {"truncated", good.substr(0, good.size() * 2 / 3)},
        {"deep", with("\"value\": [4, 3, 4, 7]", "\"value\": " + std::string(100000, '[') + std::string(100000, ']'))},
        {"wrong-type", with("\"variants\": [", "\"variants\": {\"0\": [")},
        {"absurd", with("\"points\": 2", "\"points\": 1e400")},
        {"duplicate", with("\"kind\": \"product\"", "\"kind\": \"product\", \"kind\": \"norm\"")},
        {"huge-string", with("\"Hand-written\"", json(std::string(10'000'000, 't')).dump())},
        {"overflow", with("[2,1,0,1]", "[9223372036854775807,1,0,1]")},
    };
    const fs::path answers = write_text(folder / "answers.csv", "student_id,item,answer\na1,product-1,\"[4, 3, 4, 7]\"\n");
    for (const auto& [name, text] : keys) {
        const fs::path key = write_text(folder / (name + ".json"), text);
        const auto checked =
            qtutor_run("check", {"--key", key.string(), "--item", "product-1", "--answer", "[4, 3, 4, 7]"});
        EXPECT_EQ(checked.status, 2) << name;
        EXPECT_EQ(line_count(checked.err), 1) << name << ": " << checked.err;
        EXPECT_EQ(checked.err.rfind("qtutor: error: " + key.string() + ": ", 0), 0U) << name << ": " << checked.err;
        EXPECT_EQ(checked.out, "") << name;

        const fs::path grades = folder / (name + "-grades.csv");
        const fs::path report = folder / (name + "-report.md");
        const auto graded = qtutor_run("grade", {"--key", key.string(), "--answers", answers.string(), "--out",
                                                 grades.string(), "--report", report.string()});
        EXPECT_EQ(graded.status, 2) << name;
        EXPECT_EQ(line_count(graded.err), 1) << name << ": " << graded.err;
        EXPECT_EQ(graded.err.rfind("qtutor: error: " + key.string() + ": ", 0), 0U) << name << ": " << graded.err;
        EXPECT_FALSE(fs::exists(grades)) << name;
        EXPECT_FALSE(fs::exists(report)) << name;
    }
    // Nothing else was left in the folder (no staged files).
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) ++files;
    EXPECT_EQ(files, keys.size() + 1);
}

TEST(HostileRoster, AHostileRosterIsOneError) {
    auto roster_error = [](const std::string& text) {
        std::istringstream in(text);
        try {
            (void)cli::read_roster(in, "roster.csv");
            return std::string();
        } catch (const Error& e) {
            return std::string(e.what());
        }
    };
    EXPECT_EQ(roster_error("id,name\ns1,Ada\n"), "");
    EXPECT_CONTAINS(roster_error(""), "roster.csv");
    EXPECT_CONTAINS(roster_error("id,name\n\"s1,Ada\n"), "roster.csv");
    EXPECT_CONTAINS(roster_error("id,name\ns1,Ada\ns1,Bob\n"), "roster.csv:3: duplicate student id 's1' (first on line 2)");
    EXPECT_CONTAINS(roster_error(std::string("id,name\n") + std::string(20'000'000, 'x') + ",A\n"), "roster.csv");
    EXPECT_EQ(roster_error(std::string("id,name\ns1,A\0B\n", 15)), "");
}

// What 64 bits could not hold is computed exactly (the answers checked with Python's
// integers); only the digit limit and approximate angles beyond trust are refused.
TEST(HostileNumbers, SolveComputesExactlyAtAnySizeAndRefusesOnlyTheAbsurd) {
    struct Case {
        std::vector<std::string> args;
        std::string answer; // "" when refused
    };
    const std::string too_long(10'001, '9');
    const std::string half_limit = "1" + std::string(5'001, '0');
    const std::vector<Case> cases{
        {{"conjugate", "[9223372036854775807,9223372036854775807,-9223372036854775807,1]"},
         "q̃ = [9223372036854775807, −9223372036854775807, 9223372036854775807, −1]"},
        {{"norm", "[3037000499,0,0,0]"}, "N(q) = 9223372030926249001"},
        {{"length", "[sqrt(4611686018427387904),0,0,0]"}, "L(q) = 2147483648"},
        // One past 64 bits, and far past: exact.
        {{"norm", "[3037000500,0,0,0]"}, "N(q) = 9223372037000250000"},
        {{"product", "[3037000500,0,0,0]", "[3037000500,0,0,0]"}, "q₁q₂ = [9223372037000250000, 0, 0, 0]"},
        {{"add", "[9223372036854775807,0,0,0]", "[1,0,0,0]"}, "q₁ + q₂ = [9223372036854775808, 0, 0, 0]"},
        {{"norm", "[-9223372036854775808,0,0,0]"}, "N(q) = 85070591730234615865843651857942052864"},
        {{"length", "[sqrt(9223372036854775807),0,0,0]"}, "L(q) = 7√188232082384791343"},
        {{"add", "[1/9223372036854775807,0,0,0]", "[1/9223372036854775806,0,0,0]"},
         "q₁ + q₂ = [18446744073709551613/85070591730234615838173535747377725442, 0, 0, 0]"},
        {{"inverse", "[1,9223372036854775807,0,0]"},
         "q⁻¹ = [1/85070591730234615847396907784232501250, −9223372036854775807/85070591730234615847396907784232501250, 0, 0]"},
        {{"matrix", "[2147483648,2147483648,2147483648,2147483648]"}, "R = [[0, 0, 1], [1, 0, 0], [0, 1, 0]]"},
        {{"rotate", "[1,1,1,1]", "(9223372036854775807,0,0)"}, "u⃗′ = (0, 9223372036854775807, 0)"},
        {{"combine", "9223372036854775807", "[2,0,0,0]", "1", "[0,0,0,0]"},
         "9223372036854775807q₁ + q₂ = [18446744073709551614, 0, 0, 0]"},
        {{"rotation", "(9223372036854775807,9223372036854775807,0)", "90"}, "q = [√2/2, 1/2, 1/2, 0]"},
        // Beyond the digit limit: refused with the limit named.
        {{"norm", "[" + too_long + ",0,0,0]"}, ""},
        {{"norm", "[" + half_limit + ",0,0,0]"}, ""},
        // Huge angles: reduced exactly (10^18° = 2,777,777,777,777,777·360° + 280°), never
        // through a double that has lost every digit of the turn.
        {{"rotation", "(1,0,0)", "1000000000000000000"}, "q ≈ [0.7660, −0.6428, 0, 0]"},
        {{"rotation", "(1,0,0)", "1000000000000000620"}, "q = [0, −1, 0, 0]"},
        {{"rotation", "(1,0,0)", "-999999999999999999/7"}, "q ≈ [−0.8526, −0.5225, 0, 0]"},
        {{"rotation", "(1,0,0)", "99999999999999999999999"}, "q ≈ [0.7604, −0.6494, 0, 0]"}, // half-angle 319.5°
        // An approximate angle so large that its conversion from radians has lost the 4th decimal.
        {{"rotation", "(1,0,0)", "1000000000000rad"}, ""},
    };
    for (const auto& c : cases) {
        const auto r = qtutor_run("solve", c.args);
        const std::string what = c.args.at(0) + " " + c.args.at(1);
        if (c.answer.empty()) {
            EXPECT_EQ(r.status, 2) << what << ": " << r.out;
            EXPECT_EQ(r.out, "") << what;
            EXPECT_EQ(r.err.rfind("qtutor: error: ", 0), 0U) << what << ": " << r.err;
            if (c.args.at(0) == "norm") {
                EXPECT_CONTAINS(r.err, "more than 10000 digits");
            }
        } else {
            EXPECT_EQ(r.status, 0) << what << ": " << r.err;
            EXPECT_CONTAINS(r.out, "Answer: " + c.answer);
        }
    }
}
