#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <array>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/model/problem.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/solution/latex_renderer.hpp"
#include "qtutor/catalog/phrase_catalog.hpp"
#include "qtutor/render/solution/solution_renderer.hpp"
#include "support/required_tool.hpp"

using namespace qtutor;

namespace {

Number root(std::int64_t n, Rational c) { return Exact::sqrt_of(n, c); }
Number frac(std::int64_t p, std::int64_t q) { return Rational(p, q); }
Quaternion quat(Number w, Number x, Number y, Number z) { return Quaternion{std::move(w), std::move(x), std::move(y), std::move(z)}; }
Vec3 vec(Number x, Number y, Number z) { return Vec3{std::move(x), std::move(y), std::move(z)}; }

Problem make(Kind kind) {
    Problem p;
    p.kind = kind;
    return p;
}

// The KindInfo::example of every kind, plus harder cases: an approximate
// angle, a 45° rotation (cos 22.5° has no exact form), a non-unit matrix input.
std::vector<Problem> problems() {
    std::vector<Problem> list;
    const Quaternion q1 = quat(2, 1, 0, -1);
    const Quaternion q2 = quat(3, 1, -2, 1);
    auto p = make(Kind::Parts);
    p.quaternions = {quat(5, 3, 1, 7)};
    list.push_back(p);
    p = make(Kind::FromParts);
    p.scalars = {Number(5)};
    p.vector = vec(2, 6, -4);
    list.push_back(p);
    for (const auto& [kind, q] : std::vector<std::pair<Kind, Quaternion>>{{Kind::Norm, quat(1, 0, 2, -3)},
                                                                          {Kind::Length, quat(1, 0, 2, 2)},
                                                                          {Kind::Normalize, quat(1, 1, 2, -1)},
                                                                          {Kind::Conjugate, quat(2, 3, -5, 7)},
                                                                          {Kind::Inverse, quat(1, 2, 2, 1)},
                                                                          {Kind::Matrix, quat(root(3, Rational(1, 2)), 0, 0, Rational(1, 2))},
                                                                          {Kind::Matrix, quat(1, 1, 0, 0)}}) {
        p = make(kind);
        p.quaternions = {q};
        list.push_back(p);
    }
    for (Kind kind : {Kind::Dot, Kind::Add, Kind::Product}) {
        p = make(kind);
        p.quaternions = {q1, q2};
        list.push_back(p);
    }
    p = make(Kind::Product);
    p.quaternions = {quat(2, 1, 0, 1), quat(3, 1, 2, 1)};
    list.push_back(p);
    p = make(Kind::Combine);
    p.scalars = {Number(3), Number(-2)};
    p.quaternions = {q1, q2};
    list.push_back(p);
    p = make(Kind::Angle);
    p.quaternions = {quat(root(2, Rational(1, 2)), Rational(1, 2), 0, Rational(1, 2)), quat(root(3, Rational(1, 2)), 0, Rational(1, 2), 0)};
    list.push_back(p);
    p = make(Kind::Angle);
    p.quaternions = {quat(root(6, Rational(1, 3)), root(6, Rational(1, 6)), 0, root(6, Rational(-1, 6))),
                     quat(Rational(1, 2), Rational(1, 2), Rational(-1, 2), Rational(1, 2))};
    list.push_back(p);
    for (const auto& [kind, axis, degrees] : std::vector<std::tuple<Kind, Vec3, int>>{{Kind::Rotation, vec(1, 2, 2), 180},
                                                                                     {Kind::Rotation, vec(1, 0, 1), 90},
                                                                                     {Kind::Rotation, vec(0, 0, 1), 45},
                                                                                     {Kind::Exp, vec(1, 2, 2), 90},
                                                                                     {Kind::Rodrigues, vec(0, 0, 1), 60}}) {
        p = make(kind);
        p.axis = axis;
        p.angle = Angle::from_degrees(Number(degrees));
        list.push_back(p);
    }
    p = make(Kind::Vector);
    p.vector = vec(1, 3, -5);
    list.push_back(p);
    p = make(Kind::Rotate);
    p.axis = vec(1, 0, 0);
    p.angle = Angle::from_degrees(Number(90));
    p.vector = vec(0, 1, 2);
    list.push_back(p);
    p = make(Kind::Rotate);
    p.quaternions = {quat(root(2, Rational(1, 2)), root(2, Rational(1, 2)), 0, 0)};
    p.vector = vec(0, 1, 2);
    list.push_back(p);
    p = make(Kind::Units);
    p.units = {quat(0, 0, -1, 0), quat(0, 1, 0, 0), quat(0, 0, 0, 1)};
    list.push_back(p);
    p = make(Kind::Compose);
    p.axis = vec(1, 0, 0);
    p.angle = Angle::from_degrees(Number(90));
    p.axis2 = vec(0, 0, 1);
    p.angle2 = Angle::from_degrees(Number(90));
    list.push_back(p);
    // from-matrix: each branch and each way of choosing the sign.
    const auto matrix = [](std::array<std::array<Number, 3>, 3> rows) {
        Matrix3 m;
        m.rows = rows;
        return m;
    };
    const Number z(0);
    const Number o(1);
    for (const Matrix3& m : {matrix({{{z, -o, z}, {o, z, z}, {z, z, o}}}), matrix({{{o, z, z}, {z, -o, z}, {z, z, -o}}}),
                             matrix({{{-o, z, z}, {z, o, z}, {z, z, -o}}}), matrix({{{-o, z, z}, {z, -o, z}, {z, z, o}}}),
                             matrix({{{frac(1, 9), frac(-8, 9), frac(4, 9)}, {frac(-8, 9), frac(1, 9), frac(4, 9)},
                                      {frac(-4, 9), frac(-4, 9), frac(-7, 9)}}}),
                             matrix({{{frac(-7, 25), frac(-24, 25), z}, {frac(-24, 25), frac(7, 25), z}, {z, z, -o}}})}) {
        p = make(Kind::FromMatrix);
        p.matrix = m;
        list.push_back(p);
    }
    // axis-angle: unit with w > 0, not unit with w < 0 (normalized and negated), a half turn.
    for (const Quaternion& q : {quat(frac(1, 2), frac(1, 2), frac(1, 2), frac(1, 2)), quat(-2, 0, 0, 2),
                                quat(0, frac(1, 3), frac(2, 3), frac(2, 3))}) {
        p = make(Kind::AxisAngle);
        p.quaternions = {q};
        list.push_back(p);
    }
    return list;
}

void collect_keys(const std::vector<Step>& steps, std::set<std::string>& keys) {
    for (const auto& s : steps) {
        if (!s.phrase.empty()) keys.insert(s.phrase);
        collect_keys(s.substeps, keys);
    }
}

std::string name_of(const Problem& p) { return std::string(kind_info(p.kind).name); }

} // namespace

TEST(RenderSolved, EveryKindCoversItsKinds) {
    std::set<Kind> covered;
    for (const auto& p : problems()) covered.insert(p.kind);
    EXPECT_EQ(covered.size(), all_kinds().size());
}

TEST(RenderSolved, EveryKindRendersInAllFormatsWithKnownPhrases) {
    for (const auto& problem : problems()) {
        SCOPED_TRACE(name_of(problem));
        const Solution solution = solve(problem);
        std::set<std::string> keys{"kind." + name_of(problem)};
        collect_keys(solution.steps, keys);
        collect_keys(solution.notes, keys);
        for (const auto& key : keys) EXPECT_TRUE(has_phrase(key)) << "content/phrases.json lacks " << key;

        const std::string text = render_text(solution);
        EXPECT_NE(text.find("\nAnswer: "), std::string::npos);
        EXPECT_NE(render_markdown(solution).find("**Answer:** $"), std::string::npos);
        EXPECT_NE(render_latex_document(solution).find("\\textbf{Answer:} \\("), std::string::npos);
        const nlohmann::json j = solution_json(solution);
        EXPECT_EQ(j["kind"], name_of(problem));
        EXPECT_FALSE(j["answer"]["value"].is_null());
        EXPECT_FALSE(j["steps"].empty());
        PrintOptions rationalized;
        rationalized.rationalize = true;
        EXPECT_NO_THROW(render_text(solution, rationalized));
        // No "1/−3" or "−0.0000" anywhere.
        EXPECT_EQ(text.find("/−"), std::string::npos) << text;
        EXPECT_EQ(text.find("−0.0000"), std::string::npos) << text;
    }
}

TEST(RenderSolved, ChapterAnswersComeOutInTextbookForm) {
    for (const auto& problem : problems()) {
        const Solution solution = solve(problem);
        const std::string answer = solution_json(solution)["answer"]["text"];
        const std::string name = name_of(problem);
        if (name == "norm") {
            EXPECT_NE(answer.find("14"), std::string::npos) << answer;
        }
        if (name == "product" && problem.quaternions[0] == quat(2, 1, 0, 1)) {
            EXPECT_NE(answer.find("[4, 3, 4, 7]"), std::string::npos) << answer;
        }
        if (name == "inverse") {
            EXPECT_NE(answer.find("[1/10, −1/5, −1/5, −1/10]"), std::string::npos) << answer;
        }
        if (name == "normalize") {
            EXPECT_NE(answer.find("[1/√7, 1/√7, 2/√7, −1/√7]"), std::string::npos) << answer;
        }
        if (name == "rotate") {
            EXPECT_NE(answer.find("(0, −2, 1)"), std::string::npos) << answer;
        }
    }
}

TEST(RenderSolved, AllKindsCompileWithPdflatex) {
    QTUTOR_REQUIRE_TOOL(std::system("pdflatex --version > /dev/null 2>&1") == 0, "pdflatex");
    // One document with every solution's fragment: one pdflatex run for all kinds.
    std::string document = "\\documentclass{article}\n\\usepackage{amsmath}\n\\usepackage{amssymb}\n\\begin{document}\n";
    for (const auto& problem : problems()) {
        const std::string single = render_latex_document(solve(problem));
        const auto begin = single.find("\\begin{document}\n") + std::string("\\begin{document}\n").size();
        const auto end = single.rfind("\\end{document}");
        document += single.substr(begin, end - begin);
    }
    document += "\\end{document}\n";
    const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "qtutor_all_kinds";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "doc.tex") << document;
    const std::string command = "cd '" + dir.string() + "' && pdflatex -interaction=nonstopmode -halt-on-error doc.tex > doc.out 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream log(dir / "doc.out");
    std::stringstream text;
    text << log.rdbuf();
    EXPECT_EQ(status, 0) << text.str();
    EXPECT_TRUE(std::filesystem::exists(dir / "doc.pdf"));
}
