#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/picture/rotation_picture.hpp"
#include "support/latex_compile.hpp"
#include "support/run_process.hpp"
#include "support/svg_shapes.hpp"

// `qtutor sheet` with pictures, on the real binary: the SVG files next to the
// Markdown key, the TikZ in the LaTeX key, --no-pictures, and the vector after
// the turn where `qtutor solve rotate` puts it.
namespace {

namespace fs = std::filesystem;
using qtutor::testing::run_process;
using qtutor::testing::svg_arrow_tip;
using qtutor::testing::svg_distance;

std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> files_under(const fs::path& folder) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(folder)) {
        // Not the set's manifest, which OutputFiles writes, not the sheet job.
        if (e.is_regular_file() && e.path().filename() != ".qtutor-set") out.push_back(fs::relative(e.path(), folder).generic_string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

qtutor::testing::ProcessResult qtutor_run(const std::vector<std::string>& args) { return run_process(QTUTOR_BINARY, args); }

} // namespace

TEST(SheetPictures, RotateVectorAfterIsWhereSolveRotatePutsIt) {
    const fs::path out = qtutor::testing::scratch_folder("sheet-pictures");
    const auto r = qtutor_run({"sheet", "--sections", "rotate,rotation", "--count", "3", "--seed", "11", "--difficulty",
                               "hard", "--formats", "md,tex,json", "--out", out.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("wrote 12 file(s)"), std::string::npos) << r.err;
    EXPECT_EQ(files_under(out), (std::vector<std::string>{
                                    "answer-key.json", "answer-key.md", "answer-key.tex", "class-key.md", "pictures/rotate-1.svg",
                                    "pictures/rotate-2.svg", "pictures/rotate-3.svg", "pictures/rotation-1.svg",
                                    "pictures/rotation-2.svg", "pictures/rotation-3.svg", "worksheet.md",
                                    "worksheet.tex"}));
    const std::string md = read(out / "answer-key.md");
    const std::string tex = read(out / "answer-key.tex");
    EXPECT_NE(tex.find("\\usepackage{tikz}"), std::string::npos);
    const nlohmann::json key = nlohmann::json::parse(read(out / "answer-key.json"));
    int rotates = 0;
    for (const auto& item : key.at("variants").at(0).at("items")) {
        const std::string id = item.at("id");
        EXPECT_NE(md.find("](pictures/" + id + ".svg)"), std::string::npos) << id;
        if (item.at("kind") != "rotate") continue;
        ++rotates;
        std::vector<std::string> args{"solve", "rotate"};
        std::vector<std::string> operands;
        for (const auto& o : item.at("parameters").at("operands")) operands.push_back(o);
        args.insert(args.end(), operands.begin(), operands.end());
        args.insert(args.end(), {"--format", "json"});
        const auto solved = qtutor_run(args);
        ASSERT_EQ(solved.status, 0) << solved.err;
        const auto value = nlohmann::json::parse(solved.out).at("answer").at("value");
        const qtutor::Point3 after{value.at(0).get<double>(), value.at(1).get<double>(), value.at(2).get<double>()};
        const qtutor::Problem problem = qtutor::read_problem(qtutor::Kind::Rotate, operands);
        const qtutor::Point3 before{problem.vector->x.to_double(), problem.vector->y.to_double(),
                                    problem.vector->z.to_double()};

        pugi::xml_document doc;
        const std::string svg_text = read(out / "pictures" / (id + ".svg"));
        ASSERT_TRUE(doc.load_string(svg_text.c_str())) << svg_text;
        const pugi::xml_node svg = doc.child("svg");
        const auto before_tip = svg_arrow_tip(svg, "vector-before");
        const auto after_tip = svg_arrow_tip(svg, "vector-after");
        ASSERT_TRUE(before_tip && after_tip);
        // The drawing's scale, from where u⃗ is drawn; then u⃗' must be at the same scale.
        // The view the picture was drawn in (the default unless it saw the turn edge-on).
        const qtutor::PictureView view = qtutor::rotation_picture(qtutor::solve(problem))->view;
        const qtutor::Point2 pb = view.project(before);
        const qtutor::Point2 pa = view.project(after);
        const double scale = std::hypot(before_tip->x, before_tip->y) / std::hypot(pb.x, pb.y);
        EXPECT_LT(svg_distance(*after_tip, {scale * pa.x, scale * pa.y}), 2e-3) << id << "\n" << svg_text;
        EXPECT_LT(svg_distance(*before_tip, {scale * pb.x, scale * pb.y}), 2e-3) << id;
    }
    EXPECT_EQ(rotates, 3);
}

TEST(SheetPictures, NoPicturesLeavesThemOut) {
    const fs::path out = qtutor::testing::scratch_folder("sheet-no-pictures");
    const auto r = qtutor_run({"sheet", "--sections", "rotate,matrix", "--count", "2", "--formats", "md,tex", "--out",
                               out.string(), "--no-pictures", "-q"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(files_under(out),
              (std::vector<std::string>{"answer-key.md", "answer-key.tex", "class-key.md", "worksheet.md", "worksheet.tex"}));
    EXPECT_EQ(read(out / "answer-key.md").find("pictures/"), std::string::npos);
    EXPECT_EQ(read(out / "answer-key.tex").find("tikz"), std::string::npos);
}

TEST(SheetPictures, RosterGetsPicturesPerStudentAndKeepsExistingOnes) {
    const fs::path out = qtutor::testing::scratch_folder("sheet-pictures-roster");
    const fs::path roster = out / "roster.csv";
    std::ofstream(roster) << "id,name\ns1,Ana\ns2,Wei\n";
    const fs::path sheet = out / "sheet";
    fs::create_directories(sheet / "s2" / "pictures");
    std::ofstream(sheet / "s2" / "pictures" / "matrix-2.svg") << "mine";
    const std::vector<std::string> args{"sheet", "--sections", "matrix", "--count", "2", "--formats", "md",
                                        "--students", roster.string(), "--out", sheet.string(), "-q"};
    const auto refused = qtutor_run(args);
    EXPECT_EQ(refused.status, 2);
    EXPECT_NE(refused.err.find("matrix-2.svg"), std::string::npos) << refused.err;
    EXPECT_EQ(files_under(sheet), (std::vector<std::string>{"s2/pictures/matrix-2.svg"}));
    EXPECT_EQ(read(sheet / "s2" / "pictures" / "matrix-2.svg"), "mine");

    std::vector<std::string> forced = args;
    forced.push_back("--force");
    const auto r = qtutor_run(forced);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(files_under(sheet),
              (std::vector<std::string>{"class-key.md", "s1/answer-key.md", "s1/pictures/matrix-1.svg", "s1/pictures/matrix-2.svg",
                                        "s1/worksheet.md", "s2/answer-key.md", "s2/pictures/matrix-1.svg",
                                        "s2/pictures/matrix-2.svg", "s2/worksheet.md"}));
    EXPECT_EQ(read(sheet / "s2" / "pictures" / "matrix-2.svg").rfind("<?xml", 0), 0U);
}
