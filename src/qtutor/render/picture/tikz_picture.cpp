#include "qtutor/render/picture/tikz_picture.hpp"

#include <fmt/format.h>

namespace qtutor {

namespace {

// The colour's name inside the picture: qt-coordinate-axis, qt-vector-after, ...
std::string colour(PictureRole role) { return std::string("qt-") + role_name(role); }

std::string point(Point2 p) { return "(" + picture_number(p.x) + "," + picture_number(p.y) + ")"; }

std::string path(const auto& list) {
    std::string out;
    for (const Point2 p : list) out += (out.empty() ? "" : " -- ") + point(p);
    return out;
}

const char* anchor(LabelAnchor a) {
    switch (a) {
    case LabelAnchor::Center: return "center";
    case LabelAnchor::North: return "north";
    case LabelAnchor::South: return "south";
    case LabelAnchor::East: return "east";
    case LabelAnchor::West: return "west";
    case LabelAnchor::NorthEast: return "north east";
    case LabelAnchor::NorthWest: return "north west";
    case LabelAnchor::SouthEast: return "south east";
    case LabelAnchor::SouthWest: return "south west";
    }
    return "center";
}

void write(std::string& out, const PictureLine& line) {
    out += fmt::format("\\draw[{},line width={}cm,line join=round{}] {};\n", colour(line.role),
                       picture_number(line.width), line.dashed ? ",dash pattern=on 0.12cm off 0.08cm" : "",
                       path(line.points));
}

void write(std::string& out, const PictureHead& head) {
    out += fmt::format("\\fill[{}] {} -- cycle;\n", colour(head.role), path(head.corners));
}

void write(std::string& out, const PictureLabel& label) {
    const std::string text = "$" + label.latex + "$";
    out += fmt::format("\\node[anchor={},inner sep=0pt,font=\\small,text={}] at {} {{{}}};\n", anchor(label.anchor),
                       colour(label.role), point(label.at), text);
}

} // namespace

std::string tikz_picture(const RotationPicture& picture) {
    std::string out = "\\begin{tikzpicture}[x=1cm,y=1cm]\n";
    for (const PictureRole role : {PictureRole::CoordinateAxis, PictureRole::RotationAxis, PictureRole::Before,
                                   PictureRole::After, PictureRole::Arc}) {
        const Rgb c = role_colour(role);
        out += fmt::format("\\definecolor{{{}}}{{RGB}}{{{},{},{}}}\n", colour(role), c.red, c.green, c.blue);
    }
    out += "\\useasboundingbox " + point(picture.min) + " rectangle " + point(picture.max) + ";\n";
    for (const auto& shape : picture.shapes) {
        std::visit([&out](const auto& s) { write(out, s); }, shape);
    }
    out += "\\end{tikzpicture}";
    return out;
}

} // namespace qtutor
