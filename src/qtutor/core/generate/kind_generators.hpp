#pragma once

#include <optional>

#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/core/generate/draw_context.hpp"
#include "qtutor/core/model/problem.hpp"

// Internal to the exercise generators: the generate layer's column of the kind
// registry (core/kinds/kind_registry.cpp).
namespace qtutor::generators {

// Each draws a candidate problem of `kind` in the operand form `form` (only rotate
// has a choice; the others take OperandForm::Standard), or gives nothing when the
// draw is degenerate or not nice enough; the caller redraws. The draws, their number
// and their order make the sheets: changing them changes every sheet of the kind.
std::optional<Problem> parts_candidate(Kind kind, OperandForm form, DrawContext& draw);
std::optional<Problem> from_parts_candidate(Kind kind, OperandForm form, DrawContext& draw);
std::optional<Problem> norm_candidate(Kind kind, OperandForm form, DrawContext& draw);
// One nonzero quaternion, of perfect-square N(q) where the range asks: length, normalize, inverse.
std::optional<Problem> perfect_square_candidate(Kind kind, OperandForm form, DrawContext& draw);
std::optional<Problem> conjugate_candidate(Kind kind, OperandForm form, DrawContext& draw);
// Two different quaternions: dot, add.
std::optional<Problem> two_quaternions_candidate(Kind kind, OperandForm form, DrawContext& draw);
std::optional<Problem> combine_candidate(Kind kind, OperandForm form, DrawContext& draw);
std::optional<Problem> product_candidate(Kind kind, OperandForm form, DrawContext& draw);
// An axis and an angle of the range's angles: rotation, exp.
std::optional<Problem> rotation_candidate(Kind kind, OperandForm form, DrawContext& draw);
std::optional<Problem> angle_candidate(Kind kind, OperandForm form, DrawContext& draw);
std::optional<Problem> vector_candidate(Kind kind, OperandForm form, DrawContext& draw);
std::optional<Problem> rotate_candidate(Kind kind, OperandForm form, DrawContext& draw);
std::optional<Problem> matrix_candidate(Kind kind, OperandForm form, DrawContext& draw);
std::optional<Problem> rodrigues_candidate(Kind kind, OperandForm form, DrawContext& draw);
// Factors i, j, k whose product depends on their order (commuting them changes it).
std::optional<Problem> units_candidate(Kind kind, OperandForm form, DrawContext& draw);
// Two turns about axes that are not parallel.
std::optional<Problem> compose_candidate(Kind kind, OperandForm form, DrawContext& draw);
// The matrix of a rotation q drawn with w ≥ 0, as matrix draws it.
std::optional<Problem> from_matrix_candidate(Kind kind, OperandForm form, DrawContext& draw);
// q = rotation(axis, angle) from the level's ranges, perhaps negated or a multiple (axis_angle range).
std::optional<Problem> axis_angle_candidate(Kind kind, OperandForm form, DrawContext& draw);

} // namespace qtutor::generators
