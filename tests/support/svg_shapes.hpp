#pragma once

#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <pugixml.hpp>

// The shapes of a qtutor rotation picture as an SVG parser sees them, in the
// picture's own coordinates (y up: the SVG's y negated back).
namespace qtutor::testing {

struct SvgPoint {
    double x = 0;
    double y = 0;
};

// "1.5,-2 3,4" -> {(1.5, 2), (3, -4)}.
inline std::vector<SvgPoint> svg_points(const std::string& text) {
    std::vector<SvgPoint> out;
    std::istringstream in(text);
    std::string pair;
    while (in >> pair) {
        const auto comma = pair.find(',');
        out.push_back({std::stod(pair.substr(0, comma)), -std::stod(pair.substr(comma + 1))});
    }
    return out;
}

// The elements of the class, in document order.
inline std::vector<pugi::xml_node> svg_elements(const pugi::xml_node& svg, const std::string& name,
                                                const std::string& cls) {
    std::vector<pugi::xml_node> out;
    for (const pugi::xml_node& n : svg.children(name.c_str())) {
        if (cls.empty() || std::string(n.attribute("class").value()) == cls) out.push_back(n);
    }
    return out;
}

// Where the arrow of a class ends: the point of its head (the first corner of
// its last <polygon>), or the last point of its last <polyline> when it has no head.
inline std::optional<SvgPoint> svg_arrow_tip(const pugi::xml_node& svg, const std::string& cls) {
    const auto heads = svg_elements(svg, "polygon", cls);
    if (!heads.empty()) return svg_points(heads.back().attribute("points").value()).front();
    const auto lines = svg_elements(svg, "polyline", cls);
    if (lines.empty()) return std::nullopt;
    return svg_points(lines.back().attribute("points").value()).back();
}

inline double svg_distance(SvgPoint a, SvgPoint b) { return std::hypot(a.x - b.x, a.y - b.y); }

} // namespace qtutor::testing
