#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "qtutor/core/generate/solved_exercises.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/picture/rotation_picture.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"
#include "qtutor/render/picture/sheet_pictures.hpp"
#include "qtutor/render/picture/svg_picture.hpp"
#include "qtutor/render/picture/tikz_picture.hpp"
#include "render/sheet_fixtures.hpp"
#include "support/latex_compile.hpp"
#include "support/operand_words.hpp"
#include "support/required_tool.hpp"
#include "support/svg_shapes.hpp"

using namespace qtutor;
using qtutor::testing::make_variant;
using qtutor::testing::operand_words;
using qtutor::testing::sample_header;
using qtutor::testing::svg_arrow_tip;
using qtutor::testing::svg_distance;
using qtutor::testing::svg_elements;
using qtutor::testing::svg_points;
using qtutor::testing::SvgPoint;

namespace {

const std::vector<std::string> rotation_sections{"rotation", "exponential", "rotate", "matrix"};

Solution solved(const std::string& kind, const std::vector<std::string>& operands) {
    return solve(read_problem(*kind_from_name(kind), operands));
}


Eigen::Vector3d eigen(const Vec3& v) { return {v.x.to_double(), v.y.to_double(), v.z.to_double()}; }

// The rotation of a problem, computed afresh with Eigen from its operands (not from the solver).
Eigen::Quaterniond eigen_rotation(const Problem& p) {
    if (!p.quaternions.empty()) {
        const Quaternion& q = p.quaternions[0];
        return Eigen::Quaterniond(q.w.to_double(), q.x.to_double(), q.y.to_double(), q.z.to_double()).normalized();
    }
    return Eigen::Quaterniond(Eigen::AngleAxisd(p.angle->radians(), eigen(*p.axis).normalized()));
}

// The vector the picture turns: rotate's own vector, else the basis vector
// least aligned with the axis (as rotation_picture documents it).
Eigen::Vector3d turned_vector(const Problem& p) {
    if (p.vector) return eigen(*p.vector);
    const Eigen::Vector3d axis = p.quaternions.empty() ? eigen(*p.axis) : eigen(p.quaternions[0].vector());
    Eigen::Vector3d::Index k = 0;
    axis.cwiseAbs().minCoeff(&k);
    return Eigen::Vector3d::Unit(k);
}

SvgPoint drawn_at(const RotationPicture& picture, const Eigen::Vector3d& v) {
    const Point2 p = picture.view.project({v.x(), v.y(), v.z()});
    return {picture.scale * p.x, picture.scale * p.y};
}

pugi::xml_node parse_svg(pugi::xml_document& doc, const std::string& svg) {
    const pugi::xml_parse_result parsed = doc.load_string(svg.c_str());
    EXPECT_TRUE(parsed) << parsed.description() << " at " << parsed.offset << "\n" << svg;
    return doc.child("svg");
}

std::vector<std::string> texts(const pugi::xml_node& svg) {
    std::vector<std::string> out;
    for (const auto& t : svg.children("text")) out.emplace_back(t.child_value());
    return out;
}

bool contains(const std::vector<std::string>& list, const std::string& what) {
    return std::find(list.begin(), list.end(), what) != list.end();
}

// Every solved rotation item of sheets at each difficulty.
std::vector<SolvedExercise> rotation_items() {
    std::vector<SolvedExercise> items;
    for (const Difficulty d : all_difficulties) {
        for (const std::uint64_t seed : {1U, 2U, 3U}) {
            for (auto& item : make_variant(d, seed, 4, std::nullopt, rotation_sections).items) items.push_back(item);
        }
    }
    return items;
}

int count_of(const std::string& text, const std::string& what) {
    int count = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++count;
    return count;
}

} // namespace

TEST(RotationPicture, ProjectionShowsZUpYRightXTowardsTheViewer) {
    const Point2 x = project({1, 0, 0});
    const Point2 y = project({0, 1, 0});
    const Point2 z = project({0, 0, 1});
    EXPECT_DOUBLE_EQ(z.x, 0);
    EXPECT_GT(z.y, 0.9);
    EXPECT_GT(y.x, 0.8);
    EXPECT_LT(x.x, 0);
    EXPECT_LT(x.y, 0);
    // Orthographic: a linear map that never lengthens.
    const Point2 sum = project({1, 2, 3});
    EXPECT_NEAR(sum.x, x.x + 2 * y.x + 3 * z.x, 1e-12);
    EXPECT_NEAR(sum.y, x.y + 2 * y.y + 3 * z.y, 1e-12);
    EXPECT_LE(std::hypot(sum.x, sum.y), std::sqrt(14.0));
}

TEST(RotationPicture, NumbersAreLocaleFreeAndShort) {
    EXPECT_EQ(picture_number(2.5), "2.5");
    EXPECT_EQ(picture_number(3.0), "3");
    EXPECT_EQ(picture_number(-1.23456), "-1.235");
    EXPECT_EQ(picture_number(-0.0001), "0");
    EXPECT_EQ(picture_number(0.1 + 0.2), "0.3");
}

TEST(RotationPicture, OnlyRotationKindsHaveOne) {
    const std::set<std::string_view> pictured{"rotation", "rotate", "matrix", "rodrigues", "exp"};
    for (const KindInfo& info : all_kinds()) {
        SCOPED_TRACE(std::string(info.name));
        const bool has_picture = pictured.count(info.name) == 1;
        EXPECT_EQ(info.picture == Picture::Rotation, has_picture);
        // The example of --help; rotate's is by an axis and an angle, by q below.
        EXPECT_EQ(rotation_picture(solved(std::string(info.name), operand_words(info.example))).has_value(), has_picture);
    }
    EXPECT_TRUE(rotation_picture(solved("rotate", {"[sqrt(2)/2,sqrt(2)/2,0,0]", "(0,1,2)"})));
}

// The check of issue 6.3: the head of "after" is where the rotation puts the vector.
TEST(RotationPicture, VectorAfterIsDrawnAtTheRotatedVector) {
    int checked = 0;
    std::set<Kind> kinds;
    for (const auto& item : rotation_items()) {
        const Problem& p = item.solution.problem;
        SCOPED_TRACE(item.exercise.id + " " + canonical_key(p));
        const auto picture = rotation_picture(item.solution);
        ASSERT_TRUE(picture);
        const Eigen::Vector3d before = turned_vector(p);
        const Eigen::Vector3d after = eigen_rotation(p) * before;
        pugi::xml_document doc;
        const pugi::xml_node svg = parse_svg(doc, svg_picture(*picture, SvgPlacement::File));
        const auto before_tip = svg_arrow_tip(svg, "vector-before");
        const auto after_tip = svg_arrow_tip(svg, "vector-after");
        ASSERT_TRUE(before_tip && after_tip);
        // Three decimals in the file: within 0.0005 cm in each coordinate.
        EXPECT_LT(svg_distance(*before_tip, drawn_at(*picture, before)), 1e-3);
        EXPECT_LT(svg_distance(*after_tip, drawn_at(*picture, after)), 1e-3)
            << "drawn at (" << after_tip->x << ", " << after_tip->y << ")";
        // A real turn moves the vector on the page too (unless seen end-on).
        const bool moves = (after - before).norm() > 0.1 * before.norm();
        const SvgPoint a = drawn_at(*picture, after);
        const SvgPoint b = drawn_at(*picture, before);
        if (moves && svg_distance(a, b) > 0.05) {
            EXPECT_GT(svg_distance(*after_tip, *before_tip), 0.05);
        }
        kinds.insert(p.kind);
        ++checked;
    }
    EXPECT_EQ(kinds.size(), 5U);
    EXPECT_GT(checked, 50);
}

TEST(RotationPicture, SvgIsStandaloneSvgWithItsParts) {
    for (const auto& item : rotation_items()) {
        SCOPED_TRACE(item.exercise.id);
        const auto picture = rotation_picture(item.solution);
        ASSERT_TRUE(picture);
        const std::string file = svg_picture(*picture, SvgPlacement::File);
        EXPECT_EQ(file.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg ", 0), 0U);
        const std::string inline_svg = svg_picture(*picture, SvgPlacement::Inline);
        EXPECT_EQ(inline_svg.rfind("<svg ", 0), 0U);
        // For screen readers: an image labelled by its caption, under an id of its own
        // (pictures share a page), and only that one id.
        const std::string named = svg_picture(*picture, SvgPlacement::Inline, "picture-" + item.exercise.id);
        pugi::xml_document inline_doc;
        const pugi::xml_node inline_root = parse_svg(inline_doc, named);
        EXPECT_STREQ(inline_root.attribute("role").value(), "img");
        const std::string title_id = "picture-" + item.exercise.id + "-title";
        EXPECT_EQ(inline_root.attribute("aria-labelledby").value(), title_id);
        EXPECT_EQ(inline_root.child("title").attribute("id").value(), title_id);
        EXPECT_EQ(inline_root.child("title").child_value(), picture->caption.text);
        EXPECT_EQ(count_of(named, " id="), 1);
        pugi::xml_document doc;
        const pugi::xml_node svg = parse_svg(doc, file);
        ASSERT_TRUE(svg);
        EXPECT_STREQ(svg.attribute("xmlns").value(), "http://www.w3.org/2000/svg");
        EXPECT_STREQ(svg.attribute("version").value(), "1.1");
        EXPECT_TRUE(std::regex_match(svg.attribute("width").value(), std::regex("[0-9.]+cm")));
        EXPECT_TRUE(std::regex_match(svg.attribute("height").value(), std::regex("[0-9.]+cm")));
        // viewBox: min x, −max y, width, height of the picture's box.
        std::istringstream box(svg.attribute("viewBox").value());
        double vx = 0, vy = 0, vw = 0, vh = 0;
        ASSERT_TRUE(box >> vx >> vy >> vw >> vh);
        EXPECT_NEAR(vx, picture->min.x, 1e-3);
        EXPECT_NEAR(vy, -picture->max.y, 1e-3);
        EXPECT_NEAR(vw, picture->max.x - picture->min.x, 1e-3);
        EXPECT_NEAR(vh, picture->max.y - picture->min.y, 1e-3);
        EXPECT_EQ(std::string(svg.child_value("title")), picture->caption.text);
        EXPECT_FALSE(picture->caption.text.empty());
        // Every shape inside the view box.
        for (const char* name : {"polyline", "polygon"}) {
            for (const auto& element : svg_elements(svg, name, "")) {
                for (const SvgPoint p : svg_points(element.attribute("points").value())) {
                    EXPECT_GE(p.x, vx - 1e-3);
                    EXPECT_LE(p.x, vx + vw + 1e-3);
                    EXPECT_GE(-p.y, vy - 1e-3);
                    EXPECT_LE(-p.y, vy + vh + 1e-3);
                }
            }
        }
        // Three coordinate axes with heads, their thin negative halves, the rotation axis, both vectors.
        EXPECT_EQ(svg_elements(svg, "polyline", "coordinate-axis").size(), 6U);
        EXPECT_EQ(svg_elements(svg, "polygon", "coordinate-axis").size(), 3U);
        EXPECT_EQ(svg_elements(svg, "polyline", "rotation-axis").size(), 1U);
        EXPECT_EQ(svg_elements(svg, "polyline", "vector-before").size(), 1U);
        EXPECT_EQ(svg_elements(svg, "polyline", "vector-after").size(), 1U);
        // The arc and its head.
        const auto arcs = svg_elements(svg, "polyline", "arc");
        ASSERT_EQ(arcs.size(), 1U);
        EXPECT_GE(svg_points(arcs[0].attribute("points").value()).size(), 2U);
        EXPECT_EQ(svg_elements(svg, "polygon", "arc").size(), 1U);
        const auto labels = texts(svg);
        for (const char* axis : {"x", "y", "z"}) EXPECT_TRUE(contains(labels, axis)) << axis;
        const Kind kind = item.solution.problem.kind;
        // Plain letters in SVG (no combining arrow, which many fonts lack), the vectors' colours.
        if (kind == Kind::Rotate) {
            EXPECT_TRUE(contains(labels, "u"));
            EXPECT_TRUE(contains(labels, "u\u2032"));
        } else {
            EXPECT_TRUE((contains(labels, "i") && contains(labels, "i\u2032")) ||
                        (contains(labels, "j") && contains(labels, "j\u2032")) ||
                        (contains(labels, "k") && contains(labels, "k\u2032")));
        }
        for (const auto& label : labels) EXPECT_EQ(label.find("\u20D7"), std::string::npos) << label;
        EXPECT_TRUE(std::any_of(labels.begin(), labels.end(),
                                [](const std::string& t) { return t.rfind("θ = ", 0) == 0 || t.rfind("θ ≈ ", 0) == 0; }));
    }
}

TEST(RotationPicture, SvgAndTikzDrawTheSameNumbers) {
    const std::regex tikz_point(R"(\((-?[0-9.]+),(-?[0-9.]+)\))");
    for (const auto& item : rotation_items()) {
        SCOPED_TRACE(item.exercise.id);
        const auto picture = rotation_picture(item.solution);
        ASSERT_TRUE(picture);
        pugi::xml_document doc;
        const pugi::xml_node svg = parse_svg(doc, svg_picture(*picture, SvgPlacement::Inline));
        std::vector<std::string> from_svg;
        for (const auto& element : svg.children()) {
            const std::string name = element.name();
            if (name != "polyline" && name != "polygon") continue;
            for (const SvgPoint p : svg_points(element.attribute("points").value())) {
                from_svg.push_back(picture_number(p.x) + "," + picture_number(p.y));
            }
        }
        const std::string tikz = tikz_picture(*picture);
        std::vector<std::string> from_tikz;
        std::istringstream lines(tikz);
        std::string line;
        int nodes = 0;
        while (std::getline(lines, line)) {
            if (line.rfind("\\node", 0) == 0) ++nodes;
            if (line.rfind("\\draw", 0) != 0 && line.rfind("\\fill", 0) != 0) continue;
            for (std::sregex_iterator m(line.begin(), line.end(), tikz_point), end; m != end; ++m) {
                from_tikz.push_back((*m)[1].str() + "," + (*m)[2].str());
            }
        }
        EXPECT_GT(from_svg.size(), 20U);
        EXPECT_EQ(from_svg, from_tikz);
        EXPECT_EQ(static_cast<std::size_t>(nodes), texts(svg).size());
        EXPECT_EQ(count_of(tikz, "\\begin{tikzpicture}"), 1);
    }
}

TEST(RotationPicture, SameInputsSameBytes) {
    const auto first = make_variant(Difficulty::Hard, 9, 3, std::nullopt, rotation_sections);
    const auto second = make_variant(Difficulty::Hard, 9, 3, std::nullopt, rotation_sections);
    ASSERT_EQ(first.items.size(), second.items.size());
    for (std::size_t i = 0; i < first.items.size(); ++i) {
        const auto a = rotation_picture(first.items[i].solution);
        const auto b = rotation_picture(second.items[i].solution);
        ASSERT_TRUE(a && b);
        EXPECT_EQ(svg_picture(*a, SvgPlacement::File), svg_picture(*b, SvgPlacement::File));
        EXPECT_EQ(tikz_picture(*a), tikz_picture(*b));
    }
}

TEST(RotationPicture, ChapterExampleRotatesUToTheAnswer) {
    // Section 9.b: u⃗ = (1, 0, 0)... turned 90° about z goes to (0, 1, 0).
    const Solution s = solved("rotate", {"(0,0,1)", "90", "(1,0,0)"});
    const auto picture = rotation_picture(s);
    ASSERT_TRUE(picture);
    pugi::xml_document doc;
    const pugi::xml_node svg = parse_svg(doc, svg_picture(*picture, SvgPlacement::File));
    const auto tip = svg_arrow_tip(svg, "vector-after");
    ASSERT_TRUE(tip);
    const Point2 y = project({0, 1, 0});
    EXPECT_NEAR(tip->x, picture->scale * y.x, 1e-3);
    EXPECT_NEAR(tip->y, picture->scale * y.y, 1e-3);
    EXPECT_EQ(picture->caption.text, "u⃗ turned about v⃗ by θ = 90° gives u⃗′.");
    EXPECT_EQ(picture->caption.latex, "$\\vec{u}$ turned about $\\vec{v}$ by $\\theta = 90^{\\circ}$ gives $\\vec{u}'$.");
}

TEST(RotationPicture, ArcTurnsTheWayOfTheAngle) {
    // About z, +90° takes i⃗ through (1, 1, 0)/√2, −90° through (1, −1, 0)/√2.
    for (const int degrees : {90, -90}) {
        SCOPED_TRACE(degrees);
        const auto picture = rotation_picture(solved("rotate", {"(0,0,1)", std::to_string(degrees), "(1,0,0)"}));
        ASSERT_TRUE(picture);
        pugi::xml_document doc;
        const pugi::xml_node svg = parse_svg(doc, svg_picture(*picture, SvgPlacement::File));
        const auto arcs = svg_elements(svg, "polyline", "arc");
        ASSERT_EQ(arcs.size(), 1U);
        const auto points = svg_points(arcs[0].attribute("points").value());
        const Eigen::Vector3d halfway = Eigen::Vector3d(1, degrees > 0 ? 1 : -1, 0).normalized();
        // The arc is the path of a point of u⃗ (0.7 of it): its middle passes 0.7·halfway.
        const SvgPoint expected = drawn_at(*picture, 0.7 * halfway);
        double nearest = 1e9;
        for (const SvgPoint p : points) nearest = std::min(nearest, svg_distance(p, expected));
        EXPECT_LT(nearest, 0.05);
        // Its head is where that point ends up.
        const Eigen::AngleAxisd turn(degrees * std::numbers::pi / 180, Eigen::Vector3d::UnitZ());
        const Eigen::Vector3d end = 0.7 * (turn * Eigen::Vector3d::UnitX());
        EXPECT_LT(svg_distance(*svg_arrow_tip(svg, "arc"), drawn_at(*picture, end)), 1e-3);
    }
}

TEST(RotationPicture, NoTurnDrawsNoAxisAndNoArc) {
    const auto picture = rotation_picture(solved("rotate", {"[1,0,0,0]", "(1,2,3)"}));
    ASSERT_TRUE(picture);
    pugi::xml_document doc;
    const pugi::xml_node svg = parse_svg(doc, svg_picture(*picture, SvgPlacement::File));
    EXPECT_TRUE(svg_elements(svg, "polyline", "rotation-axis").empty());
    EXPECT_TRUE(svg_elements(svg, "polyline", "arc").empty());
    EXPECT_LT(svg_distance(*svg_arrow_tip(svg, "vector-before"), *svg_arrow_tip(svg, "vector-after")), 1e-9);
    EXPECT_TRUE(contains(texts(svg), "θ = 0°") || picture->caption.text.find("θ = 0°") != std::string::npos);
}

TEST(RotationPicture, VectorAlongTheAxisStillShowsTheTurn) {
    // u⃗ on the axis does not move; the arc circles the axis instead.
    const auto picture = rotation_picture(solved("rotate", {"(1,1,1)", "120", "(2,2,2)"}));
    ASSERT_TRUE(picture);
    pugi::xml_document doc;
    const pugi::xml_node svg = parse_svg(doc, svg_picture(*picture, SvgPlacement::File));
    const auto arcs = svg_elements(svg, "polyline", "arc");
    ASSERT_EQ(arcs.size(), 1U);
    EXPECT_EQ(svg_elements(svg, "polygon", "arc").size(), 1U);
    EXPECT_LT(svg_distance(*svg_arrow_tip(svg, "vector-before"), *svg_arrow_tip(svg, "vector-after")), 1e-3);
}

TEST(RotationPicture, MatrixTurnsTheBasisVectorToItsColumn) {
    // q = [√2/2, 0, 0, √2/2]: 90° about z; the axis is most unlike i⃗, whose image is R's first column (0, 1, 0).
    const Solution s = solved("matrix", {"[sqrt(2)/2, 0, 0, sqrt(2)/2]"});
    const auto picture = rotation_picture(s);
    ASSERT_TRUE(picture);
    EXPECT_NE(picture->caption.text.find("θ = 90°"), std::string::npos) << picture->caption.text;
    EXPECT_NE(picture->caption.text.find("first column of R"), std::string::npos) << picture->caption.text;
    pugi::xml_document doc;
    const pugi::xml_node svg = parse_svg(doc, svg_picture(*picture, SvgPlacement::File));
    const Point2 column{project({s.answer.values[0].to_double(), s.answer.values[3].to_double(),
                                 s.answer.values[6].to_double()})};
    const auto tip = svg_arrow_tip(svg, "vector-after");
    EXPECT_NEAR(tip->x, picture->scale * column.x, 1e-3);
    EXPECT_NEAR(tip->y, picture->scale * column.y, 1e-3);
    EXPECT_NEAR(column.x, project({0, 1, 0}).x, 1e-9);
}

// Answer keys: a picture under each rotation item, none in worksheets or with pictures off.
TEST(AnswerKeyPictures, LatexAndMarkdownKeysHaveThem) {
    const SheetVariant variant = make_variant(Difficulty::Medium, 5, 2, std::nullopt, {"norm", "rotation", "rotate", "matrix"});
    const TemplateSet templates = TemplateSet::built_in();
    const int rotations = static_cast<int>(std::count_if(variant.items.begin(), variant.items.end(), [](const auto& i) {
        return kind_info(i.solution.problem.kind).picture == Picture::Rotation;
    }));
    ASSERT_EQ(rotations, 6);
    const std::string tex = render_answer_key(sample_header(), variant, DocumentFormat::Latex, templates);
    EXPECT_EQ(count_of(tex, "\\begin{tikzpicture}"), rotations);
    EXPECT_EQ(count_of(tex, "\\usepackage{tikz}"), 1);
    const std::string md = render_answer_key(sample_header(), variant, DocumentFormat::Markdown, templates);
    const auto files = picture_files(variant);
    ASSERT_EQ(files.size(), static_cast<std::size_t>(rotations));
    for (const auto& [path, svg] : files) {
        EXPECT_EQ(count_of(md, "](" + path + ")"), 1) << path;
        pugi::xml_document doc;
        EXPECT_TRUE(parse_svg(doc, svg));
    }
    EXPECT_EQ(files.front().first, "pictures/rotation-1.svg");
    for (const DocumentFormat format : {DocumentFormat::Latex, DocumentFormat::Markdown}) {
        const std::string worksheet = render_worksheet(sample_header(), variant, format, templates);
        EXPECT_EQ(worksheet.find("tikz"), std::string::npos);
        EXPECT_EQ(worksheet.find("pictures/"), std::string::npos);
    }
    SheetHeader off = sample_header();
    off.pictures = false;
    const std::string tex_off = render_answer_key(off, variant, DocumentFormat::Latex, templates);
    EXPECT_EQ(tex_off.find("tikz"), std::string::npos);
    EXPECT_EQ(render_answer_key(off, variant, DocumentFormat::Markdown, templates).find("pictures/"), std::string::npos);
    // Without rotation items the key does not load tikz.
    const SheetVariant norms = make_variant(Difficulty::Medium, 5, 2, std::nullopt, {"norm"});
    EXPECT_EQ(render_answer_key(sample_header(), norms, DocumentFormat::Latex, templates).find("tikz"), std::string::npos);
}

TEST(AnswerKeyPictures, PlannedFilesAreTheFilesWritten) {
    const GeneratorSpec& spec = generator_spec();
    for (const std::vector<std::string>& names :
         std::vector<std::vector<std::string>>{{"all"}, {"rodrigues"}, {"matrix", "norm"}, {"9.b", "6", "exp"}}) {
        for (const int count : {1, 2, 3}) {
            const auto sections = resolve_sections(names, spec);
            const auto planned = planned_picture_files(uniform_plan(sections, count, Difficulty::Medium), spec);
            for (const std::uint64_t seed : {1U, 4U}) {
                const SheetVariant variant{std::nullopt, seed,
                                           solved_exercises(sections, count, Difficulty::Medium, spec, seed)};
                std::vector<std::string> written;
                for (const auto& file : picture_files(variant)) written.push_back(file.first);
                EXPECT_EQ(written, planned) << names.front() << " " << count;
            }
        }
    }
}

TEST(AnswerKeyPictures, LatexKeyWithPicturesCompiles) {
    const auto program = qtutor::testing::find_on_path("pdflatex");
    QTUTOR_REQUIRE_TOOL(program.has_value(), "pdflatex");
    const SheetVariant variant = make_variant(Difficulty::Hard, 3, 2, Student{"s1", "Ada"}, rotation_sections);
    const std::string tex = render_answer_key(sample_header(), variant, DocumentFormat::Latex, TemplateSet::built_in());
    ASSERT_EQ(count_of(tex, "\\begin{tikzpicture}"), 8);
    const auto run = qtutor::testing::compile_latex(*program, tex, "pictures-answer-key");
    ASSERT_EQ(run.status, 0) << run.log.substr(run.log.size() > 3000 ? run.log.size() - 3000 : 0);
    EXPECT_EQ(run.log.find("\n! "), std::string::npos);
    EXPECT_TRUE(qtutor::testing::overfull_hbox_widths(run.log).empty()) << qtutor::testing::overfull_report(run.log, 0);
}

namespace {

// How round the drawn arc is: the square root of the ratio of the smaller to the
// larger principal variance of its points (1 for a whole circle seen face-on,
// the ellipse's axis ratio for a whole ellipse, 0 for a straight line).
double arc_roundness(const std::vector<SvgPoint>& points) {
    double mx = 0, my = 0;
    for (const SvgPoint p : points) {
        mx += p.x;
        my += p.y;
    }
    mx /= static_cast<double>(points.size());
    my /= static_cast<double>(points.size());
    double sxx = 0, syy = 0, sxy = 0;
    for (const SvgPoint p : points) {
        sxx += (p.x - mx) * (p.x - mx);
        syy += (p.y - my) * (p.y - my);
        sxy += (p.x - mx) * (p.y - my);
    }
    const double mean = (sxx + syy) / 2;
    const double spread = std::sqrt((sxx - syy) * (sxx - syy) / 4 + sxy * sxy);
    return std::sqrt(std::max(0.0, mean - spread) / (mean + spread));
}

std::vector<SvgPoint> arc_points(const RotationPicture& picture) {
    pugi::xml_document doc;
    const pugi::xml_node svg = parse_svg(doc, svg_picture(picture, SvgPlacement::File));
    const auto arcs = svg_elements(svg, "polyline", "arc");
    return arcs.empty() ? std::vector<SvgPoint>{} : svg_points(arcs[0].attribute("points").value());
}

} // namespace

// Issue 17: a 215° turn about an axis that the default view sees edge-on was a
// short straight line. The view turns about z until the arc opens.
TEST(RotationPicture, AnArcSeenEdgeOnGetsAnotherView) {
    // (1, −√3, 0) is perpendicular to the default view's line of sight.
    const Solution s = solved("rotate", {"(1,-sqrt(3),0)", "215", "(0,0,2)"});
    auto picture = rotation_picture(s);
    ASSERT_TRUE(picture);
    EXPECT_FALSE(picture->view == PictureView{});
    const Point3 eye = picture->view.towards_viewer();
    EXPECT_GE(std::abs(eye.x * 0.5 - eye.y * std::sqrt(3.0) / 2), 0.3);
    EXPECT_GT(arc_roundness(arc_points(*picture)), 0.2);
    // The same arc in the default view: the line the issue saw.
    RotationPicture flat = *picture;
    const Eigen::Vector3d axis = Eigen::Vector3d(1, -std::sqrt(3.0), 0).normalized();
    std::vector<SvgPoint> default_points;
    for (int i = 0; i <= 40; ++i) {
        const Eigen::Vector3d p = Eigen::AngleAxisd(215 * std::numbers::pi / 180 * i / 40, axis) * Eigen::Vector3d(0, 0, 1.4);
        const Point2 q = project({p.x(), p.y(), p.z()});
        default_points.push_back({q.x, q.y});
    }
    EXPECT_LT(arc_roundness(default_points), 0.01);
    // Common turns keep the default view, so their pictures did not change.
    EXPECT_TRUE(rotation_picture(solved("rotate", {"(0,0,1)", "90", "(1,0,0)"}))->view == PictureView{});
    EXPECT_TRUE(rotation_picture(solved("rotation", {"(1,0,0)", "120"}))->view == PictureView{});
}

// On every generated sheet: no arc's plane seen within 17° of edge-on (the line
// of sight at least 0.3 along the axis) and no vector drawn at less than a quarter of its length.
TEST(RotationPicture, NoArcOrVectorIsSeenEdgeOn) {
    int changed = 0;
    const auto items = rotation_items();
    for (const auto& item : items) {
        const Problem& p = item.solution.problem;
        SCOPED_TRACE(item.exercise.id + " " + canonical_key(p));
        const auto picture = rotation_picture(item.solution);
        ASSERT_TRUE(picture);
        const Point3 eye = picture->view.towards_viewer();
        // The line of sight projects to a point: it is the view's.
        EXPECT_LT(std::hypot(picture->view.project(eye).x, picture->view.project(eye).y), 1e-12);
        const Eigen::AngleAxisd turn(eigen_rotation(p));
        if (turn.angle() > 1e-9) {
            EXPECT_GE(std::abs(Eigen::Vector3d(eye.x, eye.y, eye.z).dot(turn.axis())), 0.3 - 1e-9);
        }
        for (const Eigen::Vector3d& v : {turned_vector(p), Eigen::Vector3d(eigen_rotation(p) * turned_vector(p))}) {
            const Point2 q = picture->view.project({v.x(), v.y(), v.z()});
            EXPECT_GE(std::hypot(q.x, q.y), 0.25 * v.norm() - 1e-9);
        }
        if (!(picture->view == PictureView{})) ++changed;
    }
    std::cout << "[ views ] " << changed << " of " << items.size() << " pictures in another view than the default\n";
}

// Issue 17: the labels lacked the arrows of the captions (u⃗, u⃗′, v⃗). SVG text
// fonts lack U+20D7, so each vector's name gets a drawn arrow over its letter.
TEST(RotationPicture, VectorNamesCarryTheirArrow) {
    const auto picture = rotation_picture(solved("rotate", {"(0,0,1)", "90", "(1,0,0)"}));
    ASSERT_TRUE(picture);
    pugi::xml_document doc;
    const pugi::xml_node svg = parse_svg(doc, svg_picture(*picture, SvgPlacement::File));
    const auto arrows = svg_elements(svg, "path", "name-arrow");
    int named = 0;
    for (const auto& text : svg.children("text")) {
        const std::string value = text.child_value();
        if (value != "u" && value != "u′" && value != "v") continue;
        ++named;
        // The text's left edge and baseline, from its anchor (0.55 font sizes a character).
        const double size = std::stod(text.attribute("font-size").value());
        const double x = std::stod(text.attribute("x").value());
        const double baseline = -std::stod(text.attribute("y").value());
        const double width = 0.55 * size * (value == "u′" ? 2 : 1);
        const std::string anchor = text.attribute("text-anchor").value();
        const double left = anchor == "start" ? x : anchor == "end" ? x - width : x - width / 2;
        // Exactly one arrow sits over the first letter: within its width, above its x-height.
        int over = 0;
        for (const auto& path : arrows) {
            std::string d = path.attribute("d").value();
            std::replace(d.begin(), d.end(), 'M', ' ');
            std::replace(d.begin(), d.end(), 'L', ' ');
            const auto points = svg_points(d);
            ASSERT_EQ(points.size(), 5U) << d;
            const SvgPoint from = points[0], to = points[1];
            if (from.x >= left - 1e-3 && to.x <= left + 0.75 * size && std::abs(from.y - to.y) < 1e-9 &&
                from.y > baseline + 0.5 * size && from.y < baseline + 1.0 * size && to.x > from.x) {
                ++over;
                EXPECT_STREQ(path.attribute("stroke").value(), text.attribute("fill").value()) << value;
            }
        }
        EXPECT_EQ(over, 1) << value;
    }
    EXPECT_EQ(named, 3);
    EXPECT_EQ(arrows.size(), 3U);
    // TikZ sets the arrows itself.
    const std::string tikz = tikz_picture(*picture);
    EXPECT_NE(tikz.find("\\vec{u}'"), std::string::npos) << tikz;
    EXPECT_EQ(tikz.find("name-arrow"), std::string::npos);
}

// Issue 17: labels sat on arrows. A label takes the first place around its
// point that covers no line or arrow head, where there is one.
TEST(RotationPicture, LabelsKeepClearOfTheLines) {
    int labels = 0;
    int covering = 0;
    for (const auto& item : rotation_items()) {
        const auto picture = rotation_picture(item.solution);
        ASSERT_TRUE(picture);
        std::vector<std::pair<SvgPoint, SvgPoint>> segments;
        for (const auto& shape : picture->shapes) {
            if (const auto* l = std::get_if<PictureLine>(&shape)) {
                for (std::size_t i = 1; i < l->points.size(); ++i) {
                    segments.push_back({{l->points[i - 1].x, l->points[i - 1].y}, {l->points[i].x, l->points[i].y}});
                }
            }
        }
        for (const auto& shape : picture->shapes) {
            const auto* label = std::get_if<PictureLabel>(&shape);
            if (label == nullptr || label->role == PictureRole::CoordinateAxis) continue;
            ++labels;
            // The box as the anchor places it; sampled densely, a segment through it shows.
            const auto characters = std::count_if(label->text.begin(), label->text.end(),
                                                  [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; });
            const double w = 0.55 * picture_font_size * static_cast<double>(characters);
            const double h = 1.1 * picture_font_size;
            const std::map<LabelAnchor, std::pair<double, double>> fraction{
                {LabelAnchor::Center, {0.5, 0.5}}, {LabelAnchor::North, {0.5, 1}},    {LabelAnchor::South, {0.5, 0}},
                {LabelAnchor::East, {1, 0.5}},      {LabelAnchor::West, {0, 0.5}},     {LabelAnchor::NorthEast, {1, 1}},
                {LabelAnchor::NorthWest, {0, 1}},   {LabelAnchor::SouthEast, {1, 0}}, {LabelAnchor::SouthWest, {0, 0}}};
            const auto [fx, fy] = fraction.at(label->anchor);
            const double x0 = label->at.x - fx * w + 0.02, y0 = label->at.y - fy * h + 0.02;
            const double x1 = x0 + w - 0.04, y1 = y0 + h - 0.04;
            bool crossed = false;
            for (const auto& [a, b] : segments) {
                for (int t = 0; t <= 50 && !crossed; ++t) {
                    const double px = a.x + (b.x - a.x) * t / 50, py = a.y + (b.y - a.y) * t / 50;
                    crossed = px > x0 && px < x1 && py > y0 && py < y1;
                }
            }
            if (crossed) ++covering;
        }
    }
    std::cout << "[ labels ] " << covering << " of " << labels << " labels cover a line\n";
    EXPECT_GT(labels, 300);
    EXPECT_LE(covering * 20, labels); // at most 5 %, where every place around the point is taken
}
