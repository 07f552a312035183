#pragma once

#include <optional>
#include <vector>

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/math/matrix3.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/math/number.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/math/vec3.hpp"

namespace qtutor {

// One problem of a kind, with its operands. Which fields a kind uses:
//   parts, norm, length, normalize, conjugate, inverse, matrix, axis-angle: quaternions = {q}
//   dot, add, product, angle:                                   quaternions = {q₁, q₂}
//   combine:            scalars = {a, b}, quaternions = {q₁, q₂}
//   from-parts:         scalars = {real}, vector = v
//   vector:             vector = v
//   rotation, exp, rodrigues: axis, angle
//   rotate:             quaternions = {q} or axis + angle; vector = v
//   units:              units = the factors, each ±1, ±i, ±j or ±k
//   compose:            axis + angle (the first turn), axis2 + angle2 (the second)
//   from-matrix:        matrix = R
struct Problem {
    Kind kind = Kind::Parts;
    std::vector<Quaternion> quaternions;
    std::vector<Number> scalars;
    std::optional<Vec3> axis;
    std::optional<Angle> angle;
    std::optional<Vec3> vector;
    std::vector<Quaternion> units;
    std::optional<Vec3> axis2;
    std::optional<Angle> angle2;
    std::optional<Matrix3> matrix;
    // An operand was typed with a decimal point (0.25): the answer is shown in
    // decimals (render's PrintOptions::decimal_numbers), the values stay exact.
    bool written_in_decimals = false;
};

} // namespace qtutor
