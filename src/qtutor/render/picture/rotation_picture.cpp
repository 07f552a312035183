#include "qtutor/render/picture/rotation_picture.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "qtutor/core/base/utf8.hpp"
#include "qtutor/core/model/expr.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "qtutor/render/text/markdown_text.hpp"

namespace qtutor {

namespace {

// Sizes in centimetres.
constexpr double vector_length = 2.0;          // the turned vector
constexpr double coordinate_axis_length = 2.5; // x, y, z
constexpr double coordinate_axis_back = 1.0;   // the thin negative half of each axis
constexpr double rotation_axis_length = 3.1;   // beyond the z label when the axis is z
constexpr double rotation_axis_back = 2.2;
constexpr double arc_fraction = 0.7;  // the arc is the path of the point 0.7·u⃗, clear of the heads
constexpr double min_arc_radius = 0.35; // below it (u⃗ nearly along the axis) the arc circles the axis
constexpr double axis_arc_radius = 0.5;
constexpr double axis_arc_height = 1.8;
constexpr double head_length = 0.24;
constexpr double head_half_width = 0.085;
constexpr double font_size = picture_font_size;
constexpr double label_gap = 0.12;
constexpr double margin = 0.15;

constexpr double degree = std::numbers::pi / 180.0;

Point3 operator+(Point3 a, Point3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Point3 operator-(Point3 a, Point3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Point3 operator*(double s, Point3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot3(Point3 a, Point3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Point3 cross3(Point3 a, Point3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double length3(Point3 a) { return std::sqrt(dot3(a, a)); }

Point2 operator+(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
Point2 operator-(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
Point2 operator*(double s, Point2 a) { return {s * a.x, s * a.y}; }
double length2(Point2 a) { return std::hypot(a.x, a.y); }

// p turned by `radians` about the unit axis n (Rodrigues' formula).
Point3 turned(Point3 p, Point3 n, double radians) {
    const double c = std::cos(radians);
    const double s = std::sin(radians);
    return c * p + s * cross3(n, p) + ((1 - c) * dot3(n, p)) * n;
}

Point3 to_point(const Vec3& v) { return {v.x.to_double(), v.y.to_double(), v.z.to_double()}; }

Vec3 basis(int k) {
    return {Number(k == 0 ? 1 : 0), Number(k == 1 ? 1 : 0), Number(k == 2 ? 1 : 0)};
}

// The names and texts of a turn, in Unicode and LaTeX.
struct Spelled {
    std::string text;
    std::string latex;
};

Spelled spell(const Expr& e) { return {print(e, Syntax::Unicode), print(e, Syntax::Latex)}; }

// A label's Unicode text without the combining arrow of u⃗: browsers draw SVG
// text in one font, and the serif italics of many systems lack U+20D7 (an
// empty box where the arrow should be), so the arrow is drawn as a line
// instead (PictureLabel::arrow_over); TikZ keeps \vec.
std::string without_arrows(std::string text) {
    const std::string arrow = "\u20D7";
    for (std::size_t at = text.find(arrow); at != std::string::npos; at = text.find(arrow, at)) text.erase(at, arrow.size());
    return text;
}

// What is drawn: the unit axis (none for no turn), the angle, and a vector before and after.
struct Turn {
    std::optional<Point3> axis;
    double degrees = 0;
    Spelled angle; // θ = 90°, θ ≈ 131.81°
    Point3 before;
    Point3 after;
    Spelled before_name;
    Spelled after_name;
    Spelled axis_name;
    // The caption as words and math pieces: even entries are words, odd ones math.
    std::vector<Spelled> caption;
};

Spelled angle_label(const Number& degrees, bool approximate) {
    const Expr value = ex::degrees(ex::num(degrees));
    const Spelled v = spell(value);
    const char* relation = approximate ? " ≈ " : " = ";
    const char* latex_relation = approximate ? " \\approx " : " = ";
    return {"θ" + std::string(relation) + v.text, "\\theta" + std::string(latex_relation) + v.latex};
}

// θ of a unit direction taken from q: 2·atan2(‖v⃗‖, w), in [0°, 360°]. A value
// within 1e-9 of a half degree is taken as that (q = [√2/2, …] turns 90°).
Spelled angle_of_quaternion(double degrees) {
    const double halves = std::round(degrees * 2);
    if (std::abs(degrees * 2 - halves) < 1e-9) {
        return angle_label(Number(Rational(static_cast<std::int64_t>(halves), 2)), false);
    }
    return angle_label(Number::approximate(degrees), true);
}

const Number& value(const Answer& answer, std::size_t i) {
    if (i >= answer.values.size()) throw std::logic_error("rotation_picture: the answer has too few values");
    return answer.values[i];
}

Quaternion answer_quaternion(const Answer& answer) {
    if (answer.shape != AnswerShape::Quaternion) throw std::logic_error("rotation_picture: the answer is not a quaternion");
    return {value(answer, 0), value(answer, 1), value(answer, 2), value(answer, 3)};
}

// Column k of the answer matrix: the image of the k-th basis vector.
Vec3 answer_column(const Answer& answer, int k) {
    if (answer.shape != AnswerShape::Matrix) throw std::logic_error("rotation_picture: the answer is not a matrix");
    const auto col = static_cast<std::size_t>(k);
    return {value(answer, col), value(answer, 3 + col), value(answer, 6 + col)};
}

Vec3 answer_vector(const Answer& answer) {
    if (answer.shape != AnswerShape::Vector) throw std::logic_error("rotation_picture: the answer is not a vector");
    return {value(answer, 0), value(answer, 1), value(answer, 2)};
}

// The basis vector least aligned with the axis (the first of equals), whose turn shows best.
int least_aligned(Point3 axis) {
    const std::array<double, 3> a{std::abs(axis.x), std::abs(axis.y), std::abs(axis.z)};
    return static_cast<int>(std::min_element(a.begin(), a.end()) - a.begin());
}

const char* basis_name(int k) { return k == 0 ? "i" : k == 1 ? "j" : "k"; }
const char* column_word(int k) { return k == 0 ? "first" : k == 1 ? "second" : "third"; }

Expr arrow(const std::string& base, const std::string& superscript = {}) {
    return ex::sym(base, Decoration::Vec, {}, superscript);
}

std::optional<Point3> unit_or_none(Point3 p) {
    const double l = length3(p);
    if (!(l > 1e-12)) return std::nullopt;
    return (1 / l) * p;
}

// The axis and angle a quaternion turns by (for rotate by q and matrix).
void axis_angle_of(const Quaternion& q, Turn& turn) {
    const Point3 v{q.x.to_double(), q.y.to_double(), q.z.to_double()};
    const double w = q.w.to_double();
    turn.axis = unit_or_none(v);
    turn.degrees = turn.axis ? 2 * std::atan2(length3(v), w) / degree : 0;
    turn.angle = angle_of_quaternion(turn.degrees);
    turn.axis_name = {"axis", "\\text{axis}"};
}

void axis_angle_given(const Problem& p, Turn& turn) {
    if (!p.axis || !p.angle) throw std::logic_error("rotation_picture: the problem has no axis and angle");
    turn.axis = unit_or_none(to_point(*p.axis));
    if (!turn.axis) throw std::logic_error("rotation_picture: the axis is zero");
    turn.degrees = p.angle->degrees.to_double();
    turn.angle = angle_label(p.angle->degrees, !p.angle->degrees.is_exact());
    turn.axis_name = spell(arrow("v"));
}

Spelled words(std::string w) { return {w, w}; }

// The caption's pieces for a turned basis vector e⃗: its image by the answer
// quaternion (rotation, exp) or the answer matrix's column (matrix, rodrigues).
void sample_vector(const Solution& s, Turn& turn, int k) {
    const Expr e = arrow(basis_name(k));
    const Expr e_after = arrow(basis_name(k), "'");
    turn.before_name = spell(e);
    turn.after_name = spell(e_after);
    turn.before = to_point(basis(k));
    const Spelled e_value = spell(ex::equals({e, ex::vector({ex::num(basis(k).x), ex::num(basis(k).y), ex::num(basis(k).z)})}));
    const bool by_matrix = s.answer.shape == AnswerShape::Matrix;
    Vec3 image;
    Expr how;
    if (by_matrix) {
        image = answer_column(s.answer, k);
        how = ex::equals({e_after, ex::product({ex::sym("R"), e})});
    } else {
        image = rotate(answer_quaternion(s.answer), basis(k));
        how = ex::equals({e_after, ex::product({ex::sym("q"), ex::quaternion({ex::num(0), e}), ex::sym("q", Decoration::Tilde)})});
    }
    turn.after = to_point(image);
    const std::string column = by_matrix ? std::string(", the ") + column_word(k) + " column of R." : ".";
    const Spelled turner = words(by_matrix ? "R turns " : "The rotation q turns ");
    if (!s.problem.quaternions.empty()) {
        turn.caption = {turner, e_value, words(" about the axis of q by "), turn.angle, words(" to "), spell(how),
                        words(column)};
    } else {
        turn.caption = {turner, e_value, words(" about "), turn.axis_name, words(" by "), turn.angle, words(" to "),
                        spell(how), words(column)};
    }
}

// The given vector u⃗ and the answer u⃗' (rotate).
void given_vector(const Solution& s, Turn& turn) {
    const Problem& p = s.problem;
    if (!p.vector) throw std::logic_error("rotation_picture: a vector answer without a given vector");
    turn.before = to_point(*p.vector);
    turn.after = to_point(answer_vector(s.answer));
    turn.before_name = spell(arrow("u"));
    turn.after_name = spell(arrow("u", "'"));
    if (p.quaternions.empty()) {
        turn.caption = {words(""), turn.before_name, words(" turned about "), turn.axis_name, words(" by "),
                        turn.angle, words(" gives "), turn.after_name, words(".")};
    } else {
        turn.caption = {words(""), turn.before_name, words(" turned by q ("), turn.angle,
                        words(" about the direction of its vector part) gives "), turn.after_name, words(".")};
    }
}

// What the picture turns, from the operands and the answer's shape alone: the
// turn is the given quaternion's, or the given axis and angle; a vector answer is
// the given vector turned, a quaternion or matrix answer turns the basis vector
// least aligned with the axis.
Turn turn_of(const Solution& s) {
    const Problem& p = s.problem;
    Turn turn;
    if (!p.quaternions.empty()) {
        axis_angle_of(p.quaternions[0], turn);
    } else {
        axis_angle_given(p, turn);
    }
    switch (s.answer.shape) {
    case AnswerShape::Vector: given_vector(s, turn); return turn;
    case AnswerShape::Quaternion:
    case AnswerShape::Matrix: sample_vector(s, turn, least_aligned(turn.axis.value_or(Point3{0, 0, 1}))); return turn;
    default: break;
    }
    throw std::logic_error("rotation_picture: the answer turns no vector");
}

// Where a label in direction `dir` from its point is anchored: the opposite side of its box.
LabelAnchor anchor_towards(Point2 dir) {
    const double angle = std::atan2(dir.y, dir.x) / degree; // (−180, 180]
    const int sector = static_cast<int>(std::lround(angle / 45.0));
    switch ((sector + 8) % 8) {
    case 0: return LabelAnchor::West;
    case 1: return LabelAnchor::SouthWest;
    case 2: return LabelAnchor::South;
    case 3: return LabelAnchor::SouthEast;
    case 4: return LabelAnchor::East;
    case 5: return LabelAnchor::NorthEast;
    case 6: return LabelAnchor::North;
    default: return LabelAnchor::NorthWest;
    }
}

// The fraction of the box's width and height at which the anchor sits.
Point2 anchor_fraction(LabelAnchor a) {
    switch (a) {
    case LabelAnchor::Center: return {0.5, 0.5};
    case LabelAnchor::North: return {0.5, 1};
    case LabelAnchor::South: return {0.5, 0};
    case LabelAnchor::East: return {1, 0.5};
    case LabelAnchor::West: return {0, 0.5};
    case LabelAnchor::NorthEast: return {1, 1};
    case LabelAnchor::NorthWest: return {0, 1};
    case LabelAnchor::SouthEast: return {1, 0};
    case LabelAnchor::SouthWest: return {0, 0};
    }
    return {0.5, 0.5};
}

struct Box {
    Point2 min, max;
    bool overlaps(const Box& o) const {
        return min.x < o.max.x && o.min.x < max.x && min.y < o.max.y && o.min.y < max.y;
    }
};

// Whether the segment from a to b crosses the box (Liang–Barsky clipping).
bool crosses(const Box& box, Point2 a, Point2 b) {
    double enter = 0;
    double leave = 1;
    const Point2 d = b - a;
    const auto clip = [&](double towards, double room) {
        if (std::abs(towards) < 1e-12) return room >= 0;
        const double t = room / towards;
        if (towards < 0) enter = std::max(enter, t);
        else leave = std::min(leave, t);
        return enter <= leave;
    };
    return clip(-d.x, a.x - box.min.x) && clip(d.x, box.max.x - a.x) && clip(-d.y, a.y - box.min.y) &&
           clip(d.y, box.max.y - a.y);
}

Box label_box(const PictureLabel& label) {
    const double width = 0.55 * font_size * static_cast<double>(display_width(label.text));
    const double height = 1.1 * font_size;
    const Point2 f = anchor_fraction(label.anchor);
    const Point2 min{label.at.x - f.x * width, label.at.y - f.y * height};
    return {min, {min.x + width, min.y + height}};
}

Point2 rotated2(Point2 d, double degrees) {
    const double c = std::cos(degrees * degree);
    const double s = std::sin(degrees * degree);
    return {c * d.x - s * d.y, s * d.x + c * d.y};
}

class SceneBuilder {
public:
    explicit SceneBuilder(RotationPicture& picture) : m_picture(picture) {}

    // A straight or bent line with an arrow head at its last point, pointing
    // along `direction` (the last segment when it has no length).
    void arrow(PictureRole role, std::vector<Point2> points, double width, bool dashed = false,
               std::optional<Point2> direction = std::nullopt) {
        const Point2 tip = points.back();
        Point2 d = direction.value_or(tip - points[points.size() - 2]);
        const double l = length2(d);
        // A vector seen nearly end-on is too short for a head; an arc always has room.
        const bool with_head = l > 1e-9 && (points.size() > 2 || length2(tip - points.front()) > 1.2 * head_length);
        if (with_head) {
            d = (1 / l) * d;
            const Point2 normal{-d.y, d.x};
            const Point2 base = tip - head_length * d;
            // End the shaft inside the head, so that its square end does not show at
            // the point; an arc's points that fall inside the head go.
            const double inside = 0.6 * head_length;
            while (points.size() > 2 && length2(points[points.size() - 2] - tip) < inside) {
                points.erase(points.end() - 2);
            }
            points.back() = tip - inside * d;
            m_picture.shapes.push_back(PictureLine{role, std::move(points), width, dashed});
            m_picture.shapes.push_back(
                PictureHead{role, {tip, base + head_half_width * normal, base - head_half_width * normal}});
        } else {
            m_picture.shapes.push_back(PictureLine{role, std::move(points), width, dashed});
        }
    }

    void line(PictureRole role, std::vector<Point2> points, double width, bool dashed = false) {
        m_picture.shapes.push_back(PictureLine{role, std::move(points), width, dashed});
    }

    // A label near `point`, towards `direction`; when it would cover a label
    // placed before, the next of a few directions around it that does not.
    void label(PictureRole role, Point2 point, Point2 direction, const Spelled& name, bool italic = true) {
        if (length2(direction) < 1e-9) direction = {1, 1};
        direction = (1 / length2(direction)) * direction;
        // The first place clear of labels and lines (close to the point, then a
        // little further out), else the first close one clear of labels.
        std::optional<PictureLabel> chosen;
        std::optional<PictureLabel> clear_of_labels;
        std::optional<PictureLabel> clear_of_all;
        for (const double gap : {label_gap, 2.5 * label_gap}) {
            for (const double turn : {0.0, 40.0, -40.0, 80.0, -80.0, 120.0, -120.0, 180.0}) {
                const Point2 d = rotated2(direction, turn);
                PictureLabel candidate{role, point + gap * d, anchor_towards(d), without_arrows(name.text), name.latex,
                                       italic, std::nullopt};
                const Box box = label_box(candidate);
                if (!chosen) chosen = candidate;
                if (std::any_of(m_boxes.begin(), m_boxes.end(), [&](const Box& b) { return b.overlaps(box); })) continue;
                if (!clear_of_labels) clear_of_labels = candidate;
                if (!covers_a_line(box)) {
                    clear_of_all = candidate;
                    break;
                }
            }
            if (clear_of_all) break;
        }
        PictureLabel label = clear_of_all.value_or(clear_of_labels.value_or(*chosen));
        const Box box = label_box(label);
        if (name.text.find("\u20D7") != std::string::npos) {
            // Over the first letter, at the box's top, leaning as italics do.
            const double lean = italic ? 0.08 * font_size : 0;
            const double y = box.min.y + 0.98 * font_size;
            label.arrow_over = std::array<Point2, 2>{Point2{box.min.x + 0.08 * font_size + lean, y},
                                                     Point2{box.min.x + 0.52 * font_size + lean, y}};
        }
        m_boxes.push_back(box);
        m_labels.push_back(std::move(label));
    }

    // Labels go on top of every line.
    void finish() {
        for (auto& l : m_labels) m_picture.shapes.push_back(std::move(l));
        m_labels.clear();
        Box box{{0, 0}, {0, 0}};
        const auto include = [&box](Point2 p) {
            box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y)};
            box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y)};
        };
        for (const auto& shape : m_picture.shapes) {
            if (const auto* l = std::get_if<PictureLine>(&shape)) {
                for (const Point2 p : l->points) include(p);
            } else if (const auto* h = std::get_if<PictureHead>(&shape)) {
                for (const Point2 p : h->corners) include(p);
            } else {
                const Box b = label_box(std::get<PictureLabel>(shape));
                include(b.min);
                include(b.max);
            }
        }
        m_picture.min = {box.min.x - margin, box.min.y - margin};
        m_picture.max = {box.max.x + margin, box.max.y + margin};
    }

private:
    // Whether any line or arrow head drawn so far passes through the box.
    bool covers_a_line(const Box& box) const {
        const auto crossed = [&box](const auto& points) {
            for (std::size_t i = 1; i < points.size(); ++i) {
                if (crosses(box, points[i - 1], points[i])) return true;
            }
            return false;
        };
        for (const auto& shape : m_picture.shapes) {
            if (const auto* l = std::get_if<PictureLine>(&shape); l != nullptr && crossed(l->points)) return true;
            if (const auto* h = std::get_if<PictureHead>(&shape)) {
                const std::vector<Point2> outline{h->corners[0], h->corners[1], h->corners[2], h->corners[0]};
                if (crossed(outline)) return true;
            }
        }
        return false;
    }

    RotationPicture& m_picture;
    std::vector<PictureLabel> m_labels;
    std::vector<Box> m_boxes;
};

PictureCaption caption_of(const std::vector<Spelled>& pieces) {
    PictureCaption c;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const Spelled& p = pieces[i];
        if (i % 2 == 0) {
            c.text += p.text;
            c.latex += p.latex;
            c.markdown += markdown_text(p.text);
        } else if (!p.latex.empty()) {
            c.text += p.text;
            c.latex += "$" + p.latex + "$";
            c.markdown += markdown_math(p.latex);
        }
    }
    return c;
}

// How well a view shows the turn, from 0 (edge-on) to 1 (well enough): the arc's
// plane, across the axis, must not be seen within about 17° of edge-on (the
// ellipse at least 0.3 as wide as long), and neither vector foreshortened to
// less than a quarter of its length.
double view_score(const PictureView& view, const Turn& turn) {
    const Point3 eye = view.towards_viewer();
    double score = 1;
    if (turn.axis && std::abs(turn.degrees) > 1e-9) score = std::min(score, std::abs(dot3(eye, *turn.axis)) / 0.3);
    for (const Point3 v : {turn.before, turn.after}) {
        const double l = length3(v);
        if (l > 1e-12) score = std::min(score, length2(view.project(v)) / l / 0.25);
    }
    return std::min(score, 1.0);
}

// The default view when it shows the turn well; otherwise the nearest to it of
// the views around z (30° steps either way, then from higher up) that does, or
// the best of them.
PictureView choose_view(const Turn& turn) {
    PictureView best;
    double best_score = view_score(best, turn);
    for (const double elevation : {20.0, 35.0, 50.0}) {
        for (const double offset : {0.0, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0, 120.0, -120.0, 150.0, -150.0, 180.0}) {
            if (best_score >= 1) return best;
            const PictureView view{PictureView{}.azimuth + offset, elevation};
            const double score = view_score(view, turn);
            if (score > best_score) {
                best = view;
                best_score = score;
            }
        }
    }
    return best;
}

RotationPicture draw(const Turn& turn) {
    RotationPicture picture;
    picture.view = choose_view(turn);
    const PictureView& view = picture.view;
    const auto on_page = [&view](const Point3& p) { return view.project(p); };
    const double before_length = length3(turn.before);
    picture.scale = before_length > 1e-12 ? vector_length / before_length : vector_length;
    const double s = picture.scale;
    SceneBuilder scene(picture);
    const Point2 origin{0, 0};

    // The coordinate axes, their negative halves thin.
    const std::array<Point3, 3> units{Point3{1, 0, 0}, Point3{0, 1, 0}, Point3{0, 0, 1}};
    const std::array<const char*, 3> axis_names{"x", "y", "z"};
    for (std::size_t k = 0; k < 3; ++k) {
        const Point2 d = on_page(units[k]);
        scene.line(PictureRole::CoordinateAxis, {-coordinate_axis_back * d, origin}, 0.012);
        scene.arrow(PictureRole::CoordinateAxis, {origin, coordinate_axis_length * d}, 0.02);
    }

    // The rotation axis, dashed, through the origin.
    if (turn.axis) {
        const Point2 d = on_page(*turn.axis);
        scene.arrow(PictureRole::RotationAxis, {-rotation_axis_back * d, rotation_axis_length * d}, 0.025, true,
                    length2(d) > 1e-9 ? std::optional<Point2>(d) : std::nullopt);
    }

    // The arc of the turn: the path of arc_fraction·u⃗ as it turns by θ, or,
    // when that circle is too small to see, a circle around the axis.
    std::optional<Point2> angle_at;
    std::optional<Point2> angle_direction;
    if (turn.axis && std::abs(turn.degrees) > 1e-9) {
        const Point3 n = *turn.axis;
        const double sweep = std::fmod(turn.degrees, 360.0) == 0 ? std::copysign(360.0, turn.degrees)
                                                                  : std::fmod(turn.degrees, 360.0);
        Point3 start = (arc_fraction * s) * turn.before;
        Point3 center = dot3(start, n) * n;
        if (length3(start - center) < min_arc_radius) {
            // Any direction across the axis will do: the basis vector least aligned with it.
            const Point3 e = units[static_cast<std::size_t>(least_aligned(n))];
            const Point3 across = (1 / length3(e - dot3(e, n) * n)) * (e - dot3(e, n) * n);
            center = axis_arc_height * n;
            start = center + axis_arc_radius * across;
        }
        const int segments = std::max(4, static_cast<int>(std::ceil(std::abs(sweep) / 4.0)));
        std::vector<Point2> points;
        for (int i = 0; i <= segments; ++i) {
            points.push_back(on_page(center + turned(start - center, n, sweep * degree * i / segments)));
        }
        const Point3 finish = center + turned(start - center, n, sweep * degree);
        const Point2 tangent = on_page(std::copysign(1.0, sweep) * cross3(n, finish - center));
        scene.arrow(PictureRole::Arc, std::move(points), 0.025, false,
                    length2(tangent) > 1e-3 ? std::optional<Point2>(tangent) : std::nullopt);
        const Point3 middle = center + turned(start - center, n, sweep * degree / 2);
        angle_at = on_page(middle);
        angle_direction = on_page(middle - center);
    }

    // The vectors before and after.
    const Point2 before = s * on_page(turn.before);
    const Point2 after = s * on_page(turn.after);
    scene.arrow(PictureRole::Before, {origin, before}, 0.04);
    scene.arrow(PictureRole::After, {origin, after}, 0.04);

    // Labels, the most important first so that they get their best places.
    scene.label(PictureRole::After, after, after, turn.after_name);
    scene.label(PictureRole::Before, before, before, turn.before_name);
    if (turn.axis) {
        const Point2 d = on_page(*turn.axis);
        scene.label(PictureRole::RotationAxis, rotation_axis_length * d, d, turn.axis_name, turn.axis_name.text != "axis");
    }
    if (angle_at) scene.label(PictureRole::Arc, *angle_at, *angle_direction, turn.angle, false);
    for (std::size_t k = 0; k < 3; ++k) {
        const Point2 d = on_page(units[k]);
        scene.label(PictureRole::CoordinateAxis, coordinate_axis_length * d, d, {axis_names[k], axis_names[k]});
    }
    scene.finish();
    picture.caption = caption_of(turn.caption);
    return picture;
}

} // namespace

Point2 PictureView::project(const Point3& p) const {
    const double a = azimuth * degree;
    const double e = elevation * degree;
    const double right = -std::sin(a) * p.x + std::cos(a) * p.y;
    const double up = -std::sin(e) * std::cos(a) * p.x - std::sin(e) * std::sin(a) * p.y + std::cos(e) * p.z;
    return {right, up};
}

Point3 PictureView::towards_viewer() const {
    const double a = azimuth * degree;
    const double e = elevation * degree;
    return {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
}

Point2 project(const Point3& p) { return PictureView{}.project(p); }

const char* role_name(PictureRole role) {
    switch (role) {
    case PictureRole::CoordinateAxis: return "coordinate-axis";
    case PictureRole::RotationAxis: return "rotation-axis";
    case PictureRole::Before: return "vector-before";
    case PictureRole::After: return "vector-after";
    case PictureRole::Arc: return "arc";
    }
    return "";
}

Rgb role_colour(PictureRole role) {
    switch (role) {
    case PictureRole::CoordinateAxis: return {128, 128, 128};
    case PictureRole::RotationAxis: return {51, 51, 51};
    case PictureRole::Before: return {31, 95, 191};
    case PictureRole::After: return {192, 57, 43};
    case PictureRole::Arc: return {46, 139, 87};
    }
    return {0, 0, 0};
}

std::optional<RotationPicture> rotation_picture(const Solution& solution) {
    if (kind_info(solution.problem.kind).picture != Picture::Rotation) return std::nullopt;
    return draw(turn_of(solution));
}

std::string picture_number(double value) {
    // std::to_chars: the same digits as printf's %.3f, without parsing a format (thousands per page).
    char buffer[64];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 3);
    if (error != std::errc{}) throw std::logic_error("picture_number: a coordinate beyond any picture");
    std::string out(buffer, end);
    while (out.back() == '0') out.pop_back();
    if (out.back() == '.') out.pop_back();
    if (out == "-0") out = "0";
    return out;
}

} // namespace qtutor
