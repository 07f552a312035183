// Kind from-matrix (issue 16) through the real binary: its optional section in sheets of
// every format (md, tex, json, html, moodle, and practice where the module is built) at
// every level, its key read back, `check` accepting −q and naming the transpose, `solve`
// refusing a matrix that is no rotation in one line, and `all` without it.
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

TEST(FromMatrixCommand, ItsSectionMakesSheetsInEveryFormatAtEveryLevel) {
    const bool practice = practice_pages_available();
    for (const std::string level : {"easy", "medium", "hard"}) {
        const fs::path out = sheet_in_every_format("from-matrix-" + level, {"--sections", "from-matrix", "--count", "3",
                                                                            "--seed", "10", "--difficulty", level});
        const json key = json::parse(read_text(out / "answer-key.json"));
        const auto& items = key.at("variants").at(0).at("items");
        ASSERT_EQ(items.size(), 3U);
        const std::string worksheet = read_text(out / "worksheet.md");
        const std::string answer_key = read_text(out / "answer-key.md");
        for (const auto& item : items) {
            EXPECT_EQ(item.at("kind").get<std::string>(), "from-matrix");
            EXPECT_TRUE(item.at("check").at("accept_negated").get<bool>());
            EXPECT_NE(worksheet.find(item.at("prompt").at("markdown").get<std::string>()), std::string::npos) << level;
            EXPECT_NE(answer_key.find(item.at("answer").at("latex").get<std::string>()), std::string::npos) << level;
            // The operands read back to a rotation matrix whose quaternion is the key's answer.
            const Problem p = item_problem(item);
            ASSERT_TRUE(p.matrix.has_value());
            EXPECT_TRUE(is_rotation_matrix(*p.matrix));
            const Answer answer = solve(p).answer;
            ASSERT_EQ(answer.values.size(), 4U);
            const Quaternion q{answer.values[0], answer.values[1], answer.values[2], answer.values[3]};
            EXPECT_EQ(rotation_matrix(q), *p.matrix);
            EXPECT_GE(q.w.sign(), 0);
        }
        EXPECT_NE(read_text(out / "worksheet.tex").find("Quaternion of a rotation matrix"), std::string::npos);
        EXPECT_NE(read_text(out / "answer-key.html").find("Quaternion of a rotation matrix"), std::string::npos);
        EXPECT_NE(read_text(out / "moodle.xml").find("Quaternion of a rotation matrix"), std::string::npos);
        if (practice) {
            EXPECT_NE(read_text(out / "practice.html").find("from-matrix"), std::string::npos);
        }
    }
}

TEST(FromMatrixCommand, AllAndChapterTenLeaveItOut) {
    for (const std::vector<std::string>& args : {std::vector<std::string>{"--seed", "16"}, {"--sections", "10", "--seed", "16"}}) {
        const json key = json::parse(read_text(make_key(fresh_folder("from-matrix-all"), args)));
        for (const auto& item : key.at("variants").at(0).at("items")) EXPECT_NE(item.at("kind"), "from-matrix");
    }
}

TEST(FromMatrixCommand, CheckAcceptsMinusQAndNamesTheTranspose) {
    const fs::path key = make_key(fresh_folder("from-matrix-check"), {"--sections", "from-matrix", "--seed", "5", "--count", "1"});
    const Problem p = item_problem(key_item(key, "from-matrix-1"));
    const Answer right = solve(p).answer;
    std::vector<Number> negated;
    for (const Number& v : right.values) negated.push_back(-v);
    auto r = run_qtutor({"check", "--key", key.string(), "--item", "from-matrix-1", "--answer",
                         answer_text(AnswerShape::Quaternion, negated)});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("Verdict: correct"), std::string::npos) << r.out;
    // The quaternion of Rᵀ is q̃.
    const Quaternion q{right.values[0], right.values[1], right.values[2], right.values[3]};
    const Quaternion wrong = conjugate(q);
    r = run_qtutor({"check", "--key", key.string(), "--item", "from-matrix-1", "--answer",
                    answer_text(AnswerShape::Quaternion, {wrong.w, wrong.x, wrong.y, wrong.z}), "--format", "json"});
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    EXPECT_EQ(json::parse(r.out).at("mistake").at("key"), "from_matrix.transposed") << r.out;
}

TEST(FromMatrixCommand, SolveRefusesAMatrixThatIsNoRotationInOneLine) {
    for (const std::string m : {"[[1,0,0],[0,1,0],[0,0,-1]]", "[[1,1,0],[0,1,0],[0,0,1]]"}) {
        const auto r = run_qtutor({"solve", "from-matrix", m});
        EXPECT_EQ(r.status, 2) << m;
        EXPECT_TRUE(r.out.empty()) << r.out;
        ASSERT_FALSE(r.err.empty());
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    }
    // A matrix that cannot be read is an input error, shown with its position as every other.
    EXPECT_EQ(run_qtutor({"solve", "from-matrix", "[[1,0],[0,1]]"}).status, 2);
    const auto ok = run_qtutor({"solve", "from-matrix", "[[0,-1,0],[1,0,0],[0,0,1]]"});
    EXPECT_EQ(ok.status, 0) << ok.err;
    EXPECT_NE(ok.out.find("q = [√2/2, 0, 0, √2/2]"), std::string::npos) << ok.out;
}
