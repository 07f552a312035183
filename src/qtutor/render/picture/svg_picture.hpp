#pragma once

#include <string>
#include <string_view>

#include "qtutor/render/picture/rotation_picture.hpp"

namespace qtutor {

// A file of its own (with the <?xml …?> declaration), or an element to put inside an HTML page.
enum class SvgPlacement { File, Inline };

// The picture as SVG 1.1: xmlns, viewBox in centimetres (y pointing down, so
// a point (x, y) of the picture is written (x, −y)), width and height in cm,
// the caption as <title>, then each shape as a <polyline>, <polygon> or <text>
// whose class is its role ("vector-after"). For screen readers the <svg> is
// role="img", labelled by its <title>, whose id is `name` + "-title": pictures
// that share a page need names of their own (the exercise's id). Same picture,
// same bytes.
std::string svg_picture(const RotationPicture& picture, SvgPlacement placement, std::string_view name = "picture");

} // namespace qtutor
