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
};

// How many values an answer of the shape holds: 1, 1, 4, 3, 9, 4.
constexpr std::size_t answer_value_count(AnswerShape shape) {
    switch (shape) {
        case AnswerShape::Scalar:
        case AnswerShape::Angle: return 1;
        case AnswerShape::Vector: return 3;
        case AnswerShape::Quaternion:
        case AnswerShape::Parts: return 4;
        case AnswerShape::Matrix: return 9;
    }
    return 0;
}

} // namespace qtutor
