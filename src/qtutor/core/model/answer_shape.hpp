#pragma once

#include <cstddef>

namespace qtutor {

// What the final answer is, which decides how values are laid out and checked.
enum class AnswerShape {
    Scalar,     // values = {x}: norm, length, dot
    Angle,      // values = {degrees}
    Quaternion, // values = {w, x, y, z}
    Vector,     // values = {x, y, z}
    Matrix,     // values = 9 entries, row by row
    Parts,      // values = {real, x, y, z}: real part and vector part
    AxisAngle,  // values = {x, y, z, degrees}: the unit axis v̂ and the angle θ of a rotation
};

// How many values an answer of the shape holds: 1, 1, 4, 3, 9, 4, 4.
constexpr std::size_t answer_value_count(AnswerShape shape) {
    switch (shape) {
        case AnswerShape::Scalar:
        case AnswerShape::Angle: return 1;
        case AnswerShape::Vector: return 3;
        case AnswerShape::Quaternion:
        case AnswerShape::Parts:
        case AnswerShape::AxisAngle: return 4;
        case AnswerShape::Matrix: return 9;
    }
    return 0;
}

// The fewest whole points an answer of the shape splits into its components as
// the checker weighs them (each alike, except parts: the real part half, each
// vector component a sixth; axis-angle alike: the angle half, each axis component
// a sixth): 1, 1, 4, 3, 9, 6, 6. An exercise's points are a
// multiple of it, so that each component, and each box of the Moodle bank, is
// worth whole points.
constexpr int component_points_unit(AnswerShape shape) {
    return shape == AnswerShape::Parts || shape == AnswerShape::AxisAngle ? 6 : static_cast<int>(answer_value_count(shape));
}

// Whether `points` give each component of the shape whole points.
constexpr bool splits_into_whole_points(AnswerShape shape, int points) {
    return points % component_points_unit(shape) == 0;
}

// The whole points of component i when the answer is worth `points` (a multiple
// of component_points_unit): parts' real part and axis-angle's angle are 3 of every 6.
constexpr int component_points(AnswerShape shape, std::size_t i, int points) {
    const int unit = component_points_unit(shape);
    const bool half = (shape == AnswerShape::Parts && i == 0) || (shape == AnswerShape::AxisAngle && i == 3);
    const int share = half ? 3 : 1;
    return points / unit * share;
}

} // namespace qtutor
