#pragma once

#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/model/solution.hpp"

// The picture of a rotation (the kinds of Picture::Rotation: rotation, rotate, matrix, rodrigues, exp):
// the x, y, z axes, the rotation axis, a vector before and after the turn and
// the arc of the turn, in a 3-D view chosen so that the arc and the vectors are
// not seen edge-on. The geometry is made here once,
// as neutral 2-D shapes; svg_picture and tikz_picture only write them out.
namespace qtutor {

struct Point2 {
    double x = 0;
    double y = 0; // up
};

struct Point3 {
    double x = 0;
    double y = 0;
    double z = 0;
};

// An orthographic view with z up, seen from `azimuth` degrees about z (from
// the x axis towards y) and `elevation` degrees above the xy plane. The default,
// azimuth 30° and elevation 20°, shows y to the right and x towards the viewer
// (down and to the left). One model unit gives at most one unit of the plane.
struct PictureView {
    double azimuth = 30;
    double elevation = 20;
    Point2 project(const Point3& p) const;
    Point3 towards_viewer() const; // the unit vector from the origin to the eye
    bool operator==(const PictureView&) const = default;
};

// The projection of the default view.
Point2 project(const Point3& p);

// What a shape shows; writers choose its colour from this, and SVG names it as
// the class of the element ("vector-after").
enum class PictureRole { CoordinateAxis, RotationAxis, Before, After, Arc };

// The class name of a role: coordinate-axis, rotation-axis, vector-before, vector-after, arc.
const char* role_name(PictureRole role);

// The colour of a role, the same in every writer: grey axes, a dark rotation
// axis, the vector blue before and red after the turn, a green arc.
struct Rgb {
    int red, green, blue;
};
Rgb role_colour(PictureRole role);

// The height of the labels' type in centimetres (about LaTeX's \small).
inline constexpr double picture_font_size = 0.35;

// An open polyline (two points for a straight line), in centimetres.
struct PictureLine {
    PictureRole role;
    std::vector<Point2> points;
    double width = 0.02; // cm
    bool dashed = false;
};

// A filled arrow head: corners[0] is its point.
struct PictureHead {
    PictureRole role;
    std::array<Point2, 3> corners;
};

// Where the point `at` is on the label's box, as TikZ names it: West means the
// label's left edge, middle height, is at `at`.
enum class LabelAnchor { Center, North, South, East, West, NorthEast, NorthWest, SouthEast, SouthWest };

// A text label in two spellings: Unicode for SVG, LaTeX (math in $…$) for TikZ.
struct PictureLabel {
    PictureRole role;
    Point2 at;
    LabelAnchor anchor = LabelAnchor::Center;
    std::string text;
    std::string latex;
    bool italic = true; // a name (x, u⃗); an equation like θ = 90° is upright in SVG
    // For a vector's name (u⃗′), the arrow over its first letter, from its left
    // end to its point: SVG draws it as a line, since text fonts lack U+20D7;
    // TikZ sets \vec from `latex` instead.
    std::optional<std::array<Point2, 2>> arrow_over;
};

using PictureShape = std::variant<PictureLine, PictureHead, PictureLabel>;

// The caption in the spellings of the documents: Unicode text (the SVG's
// <title>, HTML), LaTeX text with $…$ math, and Markdown with $…$ math.
struct PictureCaption {
    std::string text;
    std::string latex;
    std::string markdown;
};

// A finished picture: shapes in drawing order (later ones on top), in
// centimetres, and the box they fit in.
struct RotationPicture {
    PictureView view;  // the default, unless it sees the turn's arc or a vector nearly edge-on
    double scale = 1;  // centimetres per model unit: a vector v is drawn to scale·view.project(v)
    Point2 min, max;   // the bounding box, labels and a margin included
    std::vector<PictureShape> shapes;
    PictureCaption caption;
};

// The picture of a solved problem of a kind with Picture::Rotation (kind.hpp),
// drawn from the solution's numbers (converted to double only for drawing): the
// turn of the given quaternion, or of the given axis and angle; for a vector
// answer (rotate) the given vector u⃗ and the solver's u⃗'; for a quaternion or
// matrix answer, which turns no vector of the problem's, the basis vector i⃗, j⃗
// or k⃗ least aligned with the axis and its image (q[0, e⃗]q̃ with the answer q
// for rotation and exp, a column of the answer matrix for matrix and rodrigues).
// Nothing for kinds without a picture. Throws std::logic_error for a solution
// whose operands or answer do not fit its kind.
std::optional<RotationPicture> rotation_picture(const Solution& solution);

// A coordinate as both writers print it: at most three decimals, no trailing
// zeros, no "-0", "." as the decimal point whatever the locale.
std::string picture_number(double value);

} // namespace qtutor
