// Every worked example of the chapter through `qtutor solve`, compared with
// its golden output in tests/data/golden (read against the chapter, slips
// corrected; scripts/update-golden rewrites them after a deliberate change).
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "support/run_process.hpp"

namespace {

struct Example {
    std::string name;
    std::vector<std::string> args;
};

std::vector<Example> chapter_examples() {
    std::ifstream in(std::string(QTUTOR_TEST_DATA_DIR) + "/chapter-examples.txt");
    std::vector<Example> examples;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line.starts_with('#')) continue;
        std::istringstream words(line);
        Example e;
        words >> e.name;
        e.args.push_back("solve");
        for (std::string w; words >> w;) e.args.push_back(w);
        examples.push_back(std::move(e));
    }
    return examples;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string golden(const std::string& name) {
    return read_file(std::string(QTUTOR_TEST_DATA_DIR) + "/golden/" + name + ".txt");
}

} // namespace

TEST(ChapterGolden, EveryWorkedExampleMatchesItsGoldenOutput) {
    const auto examples = chapter_examples();
    ASSERT_EQ(examples.size(), 33U) << "the list of the chapter's examples was cut";
    for (const auto& e : examples) {
        const auto r = qtutor::testing::run_process(QTUTOR_BINARY, e.args);
        ASSERT_EQ(r.status, 0) << e.name << ": " << r.err;
        const std::string expected = golden(e.name);
        ASSERT_FALSE(expected.empty()) << "no golden file for " << e.name;
        EXPECT_EQ(r.out, expected) << e.name;
    }
}

// The chapter's key lines, typed from the chapter itself (not from qtutor's
// output), stand in the golden files: the goldens were checked against them.
TEST(ChapterGolden, GoldenFilesHoldTheChaptersKeyLines) {
    const std::vector<std::pair<std::string, std::string>> key_lines = {
        {"ex1.1", "a = 5"},
        {"ex1.1", "(3, 1, 7)"},
        {"ex1.2", "q = 5 + 2i⃗ + 6j⃗ − 4k⃗"},
        {"ex1.3", "q = 10 + i⃗ + 2j⃗ + 3k⃗"},
        {"ex2.1", "N(q) = 1² + 0² + 2² + (−3)² = 1 + 0 + 4 + 9 = 14"},
        {"ex2.2", "N(q) = 1² + 0² + 1² + (−1)² = 1 + 0 + 1 + 1 = 3"},
        {"ex2.2", "L(q) = √N(q) = √3"},
        {"ex2.3", "L(q) = √N(q) = √9 = 3"},
        {"ex2.4", "q/3 = [2/3, 0, 2/3, −1/3]"},
        {"ex2.5", "q/√7 = [1/√7, 1/√7, 2/√7, −1/√7]"},
        {"ex3.1", "[2, −3, 5, −7]"},
        {"ex3.2", "[−2, −5, −9, 1]"},
        {"ex3.3", "[−3, 10, −6, 4]"},
        {"ex4.1", "q̃/3 = [1/3, 0, 1/3, −1/3]"},
        {"ex4.2", "q̃/10 = [1/10, −2/10, −2/10, −1/10] = [1/10, −1/5, −1/5, −1/10]"},
        {"ex5.a.1a", "(2)(3) + (1)(1) + (0)(−2) + (−1)(1) = 6"},
        {"ex5.a.1b", "(2)(3) + (0)(1) + (−3)(−2) + (1)(1) = 13"},
        {"ex5.b.1", "[2, 1, 0, −1] + [3, 1, −2, 1]"},
        {"ex5.b.1", "[5, 2, −2, 0]"},
        {"ex5.b.2", "3q₁ − 2q₂ = 3[2, 1, 0, −1] − 2[3, 1, −2, 1]"},
        {"ex5.b.2", "[0, 1, 4, −5]"},
        {"ex5.c.1", "3v⃗₁ = 3(1, 0, 1) = (3, 0, 3), 2v⃗₂ = 2(1, 2, 1) = (2, 4, 2)"},
        {"ex5.c.1", "(1)(1) + (0)(2) + (1)(1) = 2"},
        {"ex5.c.1", "(0 − 2)i⃗ − (1 − 1)j⃗ + (2 − 0)k⃗ = −2i⃗ + 2k⃗ = (−2, 0, 2)"},
        {"ex5.c.1", "[6 − 2, (2, 4, 2) + (3, 0, 3) + (−2, 0, 2)] = [4, 3, 4, 7]"},
        {"ex5.c.2", "2v⃗₁ = 2(1, 1, 3) = (2, 2, 6), 5v⃗₂ = 5(2, 0, 1) = (10, 0, 5)"},
        {"ex5.c.2", "(1)(2) + (1)(0) + (3)(1) = 5"},
        {"ex5.c.2", "(1 − 0)i⃗ − (1 − 6)j⃗ + (0 − 2)k⃗ = i⃗ + 5j⃗ − 2k⃗ = (1, 5, −2)"},
        {"ex5.c.2", "[10 − 5, (10, 0, 5) + (2, 2, 6) + (1, 5, −2)] = [5, 13, 7, 9]"},
        {"ex6.1", "(1, 0, 1)/√2 = (1/√2, 0, 1/√2)"},
        {"ex6.1", "θ/2 = 90°/2 = 45°"},
        {"ex6.1", "[√2/2, (√2/2)(1/√2, 0, 1/√2)] = [√2/2, 1/2, 0, 1/2]"},
        {"ex6.1-stated-axis", "[√2/2, √6/6, √6/6, √6/6]"},
        {"ex6.2", "θ/2 = 60°/2 = 30°"},
        {"ex6.2", "[√3/2, 0, 0, 1/2]"},
        {"ex6.3", "(1, 2, 2)/3 = (1/3, 2/3, 2/3)"},
        {"ex6.3", "[0, 1/3, 2/3, 2/3]"},
        {"ex7.1", "1/√6 + 1/(2√6) − 1/(2√6) = 1/√6"},
        {"ex7.1", "cos⁻¹(1/√6) ≈ 65.91°"},
        {"ex7.2", "= √6/4"},
        {"ex7.2", "cos⁻¹(√6/4) ≈ 52.24°"},
        {"ex7.3", "= −√2/2"},
        {"ex7.3", "cos⁻¹(−√2/2) = 135°"},
        {"ex8.1", "(1/3, 2/3, 2/3)"},
        {"ex8.1", "θ = 90° = π/2"},
        {"ex8.1", "√2/2 + (√2/2)v̂"},
        {"ex8.1", "e^((π/4)v̂)"},
        {"ex9a.1", "[0, 1, 3, −5]"},
        {"ex9a.2", "[0, 0, 0, 1]"},
        {"ex9b", "q = [√2/2, √2/2, 0, 0]"},
        {"ex9b", "(0, −2, 1)"},
        {"ex10-of-6.3", "[[−7/9, 4/9, 4/9], [4/9, −1/9, 8/9], [4/9, 8/9, −1/9]]"},
    };
    for (const auto& [name, line] : key_lines) {
        EXPECT_NE(golden(name).find(line), std::string::npos) << name << " lacks: " << line;
    }
}
