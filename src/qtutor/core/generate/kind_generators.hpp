#pragma once

#include <optional>

#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/core/generate/draw_context.hpp"
#include "qtutor/core/model/problem.hpp"

// Internal to the exercise generators: candidate problems by kind group, and the
// check that a candidate's answer can be computed exactly.
namespace qtutor::generators {

// A candidate problem of sections 1–5 and 9.a (parts ... product, vector), or
// nothing when the draw is degenerate or not nice enough; the caller redraws.
std::optional<Problem> algebra_candidate(Kind kind, DrawContext& draw);

// A candidate problem of sections 6–10 (rotation, angle, exp, rotate, matrix,
// rodrigues), or nothing when the draw is degenerate; the caller redraws.
std::optional<Problem> rotation_candidate(Kind kind, OperandForm form, DrawContext& draw);

// Computes the problem's answer with the core's plain functions (no steps), so
// that a problem whose exact numbers outgrow 64 bits is found here, as an
// OverflowError, and redrawn instead of failing in the solver. Also compares the
// answer's sign where the solver will (acos needs |x| ≤ 1).
void compute_answer(const Problem& problem);

} // namespace qtutor::generators
