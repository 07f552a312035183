// `qtutor solve` as a user runs it: the real binary, its output and exit status.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "qtutor/cli/solve_command.hpp"
#include "qtutor/core/model/kind.hpp"
#include "support/run_process.hpp"

using qtutor::testing::run_process;
using nlohmann::json;

namespace {

const std::string qtutor_binary = QTUTOR_BINARY;

qtutor::testing::ProcessResult solve(std::vector<std::string> args) {
    args.insert(args.begin(), "solve");
    return run_process(qtutor_binary, args);
}

json solve_json(std::vector<std::string> args) {
    args.push_back("--format");
    args.push_back("json");
    const auto r = solve(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return json::parse(r.out);
}

int count_lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

} // namespace

TEST(SolveCommand, ProductShowsTheChaptersSteps) {
    const auto r = solve({"product", "[2,1,0,1]", "[3,1,2,1]"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    // Example 5.c.1, as the chapter writes it.
    EXPECT_NE(r.out.find("3v⃗₁ = 3(1, 0, 1) = (3, 0, 3)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(1)(1) + (0)(2) + (1)(1) = 2"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(0 − 2)i⃗ − (1 − 1)j⃗ + (2 − 0)k⃗ = −2i⃗ + 2k⃗ = (−2, 0, 2)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("[6 − 2, (2, 4, 2) + (3, 0, 3) + (−2, 0, 2)] = [4, 3, 4, 7]"), std::string::npos) << r.out;
}

TEST(SolveCommand, JsonCarriesKindStepsAndAnswer) {
    const json j = solve_json({"product", "[5,1,1,3]", "[2,2,0,1]"});
    EXPECT_EQ(j["kind"], "product");
    ASSERT_FALSE(j["steps"].empty());
    for (const auto& step : j["steps"]) {
        EXPECT_TRUE(step.contains("text"));
        EXPECT_TRUE(step.contains("latex"));
    }
    EXPECT_EQ(j["answer"]["value"], json::parse("[5, 13, 7, 9]"));
    EXPECT_EQ(j["answer"]["latex"].get<std::string>().find("[5, 13, 7, 9]") != std::string::npos, true)
        << j["answer"]["latex"];
}

TEST(SolveCommand, JsonValueShapes) {
    EXPECT_EQ(solve_json({"norm", "[1,0,2,-3]"})["answer"]["value"], 14);
    EXPECT_EQ(solve_json({"parts", "[5,3,1,7]"})["answer"]["value"], json::parse(R"({"real": 5, "vector": [3, 1, 7]})"));
    EXPECT_EQ(solve_json({"rotate", "(1,0,0)", "90", "(0,1,2)"})["answer"]["value"].size(), 3U);
    const json matrix = solve_json({"matrix", "[0,1/3,2/3,2/3]"})["answer"]["value"];
    ASSERT_EQ(matrix.size(), 3U);
    EXPECT_EQ(matrix[0].size(), 3U);
    // Section 10 for q = [0, 1/3, 2/3, 2/3]: the first row is 1 − 2y² − 2z², 2xy − 2wz, 2xz + 2wy.
    EXPECT_NEAR(matrix[0][0].get<double>(), 1.0 - 8.0 / 9 - 8.0 / 9, 1e-12);
    EXPECT_NEAR(matrix[0][1].get<double>(), 4.0 / 9, 1e-12);
    const json angle = solve_json({"angle", "[sqrt(2)/2,0,sqrt(2)/2,0]", "[0,0,-1,0]"})["answer"];
    EXPECT_EQ(angle["value"], 135);
}

TEST(SolveCommand, NegativeOperandsAreNumbersNotOptions) {
    const json j = solve_json({"combine", "3", "[2,1,0,-1]", "-2", "[3,1,-2,1]"});
    EXPECT_EQ(j["answer"]["value"], json::parse("[0, 1, 4, -5]"));
    EXPECT_EQ(solve_json({"conjugate", "-k"})["answer"]["value"], json::parse("[0, 0, 0, 1]"));
}

TEST(SolveCommand, EveryKindsHelpExampleRunsInEveryFormat) {
    for (const auto& info : qtutor::all_kinds()) {
        std::vector<std::string> args{std::string(info.name)};
        std::string example(info.example);
        for (std::size_t start = 0; start < example.size();) {
            const std::size_t end = std::min(example.find(' ', start), example.size());
            args.push_back(example.substr(start, end - start));
            start = end + 1;
        }
        for (const char* format : {"text", "md", "latex", "json"}) {
            std::vector<std::string> with_format = args;
            with_format.insert(with_format.end(), {"--format", format});
            const auto r = solve(with_format);
            EXPECT_EQ(r.status, 0) << info.name << " " << format << ": " << r.err;
            EXPECT_FALSE(r.out.empty()) << info.name << " " << format;
        }
    }
}

TEST(SolveCommand, HelpListsEveryKindWithAnExample) {
    const auto r = run_process(qtutor_binary, {"solve", "--help"});
    ASSERT_EQ(r.status, 0);
    for (const auto& info : qtutor::all_kinds()) {
        EXPECT_NE(r.out.find(std::string(info.name)), std::string::npos) << info.name;
        const std::string example = "qtutor solve " + std::string(info.name) + " " + qtutor::cli::shell_quoted_operands(info.example);
        EXPECT_NE(r.out.find(example), std::string::npos) << example;
    }
    const auto top = run_process(qtutor_binary, {"--help"});
    EXPECT_EQ(top.status, 0);
    EXPECT_NE(top.out.find("rodrigues"), std::string::npos);
}

TEST(SolveCommand, RationalizeOptionMovesRootsUp) {
    const auto plain = solve({"normalize", "[1,1,2,-1]"});
    const auto rationalized = solve({"normalize", "[1,1,2,-1]", "--rationalize"});
    EXPECT_NE(plain.out.find("[1/√7, 1/√7, 2/√7, −1/√7]"), std::string::npos) << plain.out;
    EXPECT_NE(rationalized.out.find("[√7/7, √7/7, 2√7/7, −√7/7]"), std::string::npos) << rationalized.out;
}

// Every user error: one "qtutor: error:" line (plus the input and a caret for
// parse errors), exit status 2, nothing on stdout.
TEST(SolveCommand, ImpossibleProblemsAreOneClearLine) {
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"inverse", "[0,0,0,0]"}, "no inverse"},
        {{"normalize", "[0,0,0,0]"}, "normalized"},
        {{"rotation", "(0,0,0)", "90"}, "axis"},
        {{"exp", "(0,0,0)", "90"}, "axis"},
        {{"frobnicate", "[1,2,3,4]"}, "unknown kind 'frobnicate'"},
        {{"product", "[1,2,3,4]"}, "product takes 2 operands"},
        {{"norm", "[1,2,3,4]", "--bogus"}, "unknown option '--bogus'"},
        {{"norm", "[1,2,3,4]", "--format", "pdf"}, "--format"},
        {{"angle", "[0,0,0,0]", "[1,0,0,0]"}, "zero"},
    };
    for (const auto& c : cases) {
        const auto r = solve(c.args);
        EXPECT_EQ(r.status, 2) << c.args[0];
        EXPECT_EQ(r.out, "") << c.args[0];
        EXPECT_EQ(count_lines(r.err), 1) << r.err;
        EXPECT_TRUE(r.err.starts_with("qtutor: error: ")) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    }
}

TEST(SolveCommand, MalformedInputShowsWhere) {
    const auto r = solve({"norm", "[1,2,3"});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err,
              "qtutor: error: operand 1 (Q): expected ']' to close the quaternion\n"
              "  [1,2,3\n"
              "        ^\n");
    const auto wide = solve({"norm", "[√2,−1,x,3]"});
    EXPECT_EQ(wide.status, 2);
    // The caret counts characters, not bytes: it stands under the x.
    EXPECT_NE(wide.err.find("  [√2,−1,x,3]\n         ^\n"), std::string::npos) << wide.err;
}

TEST(SolveCommand, OnlyNumbersBeyondTheDigitLimitAreRefused) {
    const auto literal = solve({"norm", "[" + std::string(10'001, '9') + ",0,0,0]"});
    EXPECT_EQ(literal.status, 2);
    EXPECT_EQ(literal.out, "");
    EXPECT_NE(literal.err.find("number too large: more than 10000 digits"), std::string::npos) << literal.err;
    // Fits 64 bits as input, not when squared: exact (3.2·10^19, checked by hand).
    const auto computed = solve({"norm", "[4000000000,4000000000,0,0]"});
    EXPECT_EQ(computed.status, 0) << computed.err;
    EXPECT_NE(computed.out.find("Answer: N(q) = 32000000000000000000"), std::string::npos) << computed.out;
}

// Decimals in, decimals out (the values checked with Python's fractions): a product
// of decimals terminates and prints digit for digit, steps included; an inverse that
// does not terminate prints ≈ to the places it states; --fractions keeps fractions.
TEST(SolveCommand, DecimalOperandsGiveDecimalAnswers) {
    const auto product = solve({"product", "[1.234,2.345,3.456,4.567]", "[5.678,6.789,7.891,8.912]"});
    ASSERT_EQ(product.status, 0) << product.err;
    EXPECT_NE(product.out.find("Answer: q₁q₂ = [−76.885953, 16.454211, 39.467385, 31.970445]\n"), std::string::npos)
        << product.out;
    EXPECT_NE(product.out.find("(4.567)(8.912) = 83.892605\n"), std::string::npos) << product.out; // steps in decimals too
    EXPECT_EQ(product.out.find("/1000000"), std::string::npos) << product.out;

    const auto inverse = solve({"inverse", "[0.5,1.5,0,2]"});
    ASSERT_EQ(inverse.status, 0) << inverse.err;
    EXPECT_NE(inverse.out.find("Answer: q⁻¹ ≈ [0.076923, −0.230769, 0, −0.307692], to 6 decimal places\n"),
              std::string::npos)
        << inverse.out;
    EXPECT_NE(inverse.out.find("q⁻¹ = q̃/N(q) = q̃/6.5 = [1/13, −3/13, 0, −4/13]"), std::string::npos)
        << inverse.out; // exact steps stay exact

    const auto fractions = solve({"inverse", "[0.5,1.5,0,2]", "--fractions"});
    ASSERT_EQ(fractions.status, 0) << fractions.err;
    EXPECT_NE(fractions.out.find("Answer: q⁻¹ = [1/13, −3/13, 0, −4/13]\n"), std::string::npos) << fractions.out;

    // The matrix the 64-bit engine refused, and integers with no decimal point as before.
    const auto matrix = solve({"matrix", "[1.617,9,8/9,-3]"});
    ASSERT_EQ(matrix.status, 0) << matrix.err;
    EXPECT_NE(matrix.out.find("Answer: R ≈ [[0.790372, 0.275168, −0.547352], [0.067427, −0.927096, −0.368710], "
                              "[−0.608905, 0.254512, −0.751304]], to 6 decimal places"),
              std::string::npos)
        << matrix.out;
    const auto integers = solve({"inverse", "[1,2,2,1]"});
    EXPECT_NE(integers.out.find("Answer: q⁻¹ = [1/10, −1/5, −1/5, −1/10]\n"), std::string::npos) << integers.out;
}
