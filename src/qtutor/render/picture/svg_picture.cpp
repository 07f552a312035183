#include "qtutor/render/picture/svg_picture.hpp"

#include <fmt/format.h>

#include "qtutor/render/text/html_text.hpp"

namespace qtutor {

namespace {

std::string colour(PictureRole role) {
    const Rgb c = role_colour(role);
    return fmt::format("#{:02x}{:02x}{:02x}", c.red, c.green, c.blue);
}

// A point in SVG's coordinates: y down.
std::string point(Point2 p) { return picture_number(p.x) + "," + picture_number(-p.y); }

std::string points(const auto& list) {
    std::string out;
    for (const Point2 p : list) out += (out.empty() ? "" : " ") + point(p);
    return out;
}

const char* text_anchor(LabelAnchor a) {
    switch (a) {
    case LabelAnchor::West:
    case LabelAnchor::NorthWest:
    case LabelAnchor::SouthWest: return "start";
    case LabelAnchor::East:
    case LabelAnchor::NorthEast:
    case LabelAnchor::SouthEast: return "end";
    default: return "middle";
    }
}

// How far the baseline is above the anchor point, in font sizes: the label's
// box is 1.1 font sizes high and the baseline 0.25 above its bottom (as
// rotation_picture reckons the box).
double baseline_offset(LabelAnchor a) {
    switch (a) {
    case LabelAnchor::North:
    case LabelAnchor::NorthEast:
    case LabelAnchor::NorthWest: return 0.25 - 1.1;
    case LabelAnchor::South:
    case LabelAnchor::SouthEast:
    case LabelAnchor::SouthWest: return 0.25;
    default: return 0.25 - 0.55;
    }
}

void write(std::string& out, const PictureLine& line) {
    out += fmt::format("<polyline class=\"{}\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" "
                       "stroke-linejoin=\"round\"{}/>\n",
                       role_name(line.role), points(line.points), colour(line.role), picture_number(line.width),
                       line.dashed ? " stroke-dasharray=\"0.12 0.08\"" : "");
}

void write(std::string& out, const PictureHead& head) {
    out += fmt::format("<polygon class=\"{}\" points=\"{}\" fill=\"{}\"/>\n", role_name(head.role),
                       points(head.corners), colour(head.role));
}

void write(std::string& out, const PictureLabel& label) {
    const Point2 baseline{label.at.x, label.at.y + baseline_offset(label.anchor) * picture_font_size};
    out += fmt::format("<text class=\"{}\" x=\"{}\" y=\"{}\" font-family=\"serif\" font-size=\"{}\"{} "
                       "text-anchor=\"{}\" fill=\"{}\">{}</text>\n",
                       role_name(label.role), picture_number(baseline.x), picture_number(-baseline.y),
                       picture_number(picture_font_size), label.italic ? " font-style=\"italic\"" : "",
                       text_anchor(label.anchor), colour(label.role), html_text(label.text));
    if (label.arrow_over) {
        // A shaft and a small open head, as \vec draws it; a path, not a polyline, so
        // that the shapes of the picture's roles stay as they are.
        const auto [from, to] = *label.arrow_over;
        const double barb = 0.09 * picture_font_size / 0.35;
        out += fmt::format("<path class=\"name-arrow\" d=\"M{} L{} M{} L{} L{}\" fill=\"none\" stroke=\"{}\" "
                           "stroke-width=\"0.02\" stroke-linejoin=\"round\"/>\n",
                           point(from), point(to), point({to.x - barb, to.y + 0.6 * barb}), point(to),
                           point({to.x - barb, to.y - 0.6 * barb}), colour(label.role));
    }
}

} // namespace

std::string svg_picture(const RotationPicture& picture, SvgPlacement placement, std::string_view name) {
    const double width = picture.max.x - picture.min.x;
    const double height = picture.max.y - picture.min.y;
    const std::string title_id = html_text(std::string(name) + "-title");
    std::string out;
    if (placement == SvgPlacement::File) out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{}cm\" height=\"{}cm\" "
                       "viewBox=\"{} {} {} {}\" role=\"img\" aria-labelledby=\"{}\">\n",
                       picture_number(width), picture_number(height), picture_number(picture.min.x),
                       picture_number(-picture.max.y), picture_number(width), picture_number(height), title_id);
    out += "<title id=\"" + title_id + "\">" + html_text(picture.caption.text) + "</title>\n";
    for (const auto& shape : picture.shapes) {
        std::visit([&out](const auto& s) { write(out, s); }, shape);
    }
    out += "</svg>\n";
    return out;
}

} // namespace qtutor
