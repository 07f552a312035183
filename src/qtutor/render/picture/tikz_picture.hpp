#pragma once

#include <string>

#include "qtutor/render/picture/rotation_picture.hpp"

namespace qtutor {

// The picture as a tikzpicture environment (needs \usepackage{tikz}; the
// colours are defined inside it): the same points in cm as svg_picture writes,
// with y up, the bounding box fixed to the picture's, the labels as nodes in
// \small. Same picture, same bytes.
std::string tikz_picture(const RotationPicture& picture);

} // namespace qtutor
