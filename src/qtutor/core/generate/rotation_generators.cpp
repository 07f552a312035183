// Candidates of the rotation kinds: sections 6–10.
#include "qtutor/core/generate/kind_generators.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/math/trig.hpp"

namespace qtutor::generators {

namespace {

Problem with_axis_angle(Kind kind, const Vec3& axis, const Angle& angle) {
    Problem p;
    p.kind = kind;
    p.axis = axis;
    p.angle = angle;
    return p;
}

} // namespace

std::optional<Problem> rotation_candidate(Kind kind, OperandForm, DrawContext& draw) {
    // Both write q = [cos(θ/2), v̂ sin(θ/2)].
    const Vec3 axis = draw.axis();
    return with_axis_angle(kind, axis, draw.angle(draw.range().angles, true));
}

std::optional<Problem> rodrigues_candidate(Kind kind, OperandForm, DrawContext& draw) {
    const Vec3 axis = draw.axis();
    return with_axis_angle(kind, axis, draw.angle(draw.range().rodrigues_angles, false));
}

// The two quaternions of an `angle` exercise, or nothing when they are parallel
// (equal, negatives or multiples of each other: the angle says nothing) or, for
// special_result, when the angle is not a multiple of 15°.
std::optional<Problem> angle_candidate(Kind kind, OperandForm, DrawContext& draw) {
    const AngleInputRange& inputs = draw.range().angle_inputs;
    Quaternion q1 = inputs.unit_inputs ? draw.unit_quaternion() : draw.quaternion();
    Quaternion q2 = inputs.unit_inputs ? draw.unit_quaternion() : draw.quaternion();
    const Number d = dot(q1, q2);
    const Number n1 = norm_squared(q1);
    const Number n2 = norm_squared(q2);
    // Cauchy–Schwarz holds with equality exactly for parallel quaternions.
    if (d * d == n1 * n2) return std::nullopt;
    if (inputs.special_result) {
        const Number c = inputs.unit_inputs ? d : d / (n1 * n2).sqrt();
        if (!c.is_exact() || !exact_acos(c.exact()).has_value()) return std::nullopt;
    }
    Problem p;
    p.kind = kind;
    p.quaternions = {q1, q2};
    return p;
}

std::optional<Problem> rotate_candidate(Kind kind, OperandForm form, DrawContext& draw) {
    Problem p;
    p.kind = kind;
    Vec3 axis;
    if (form == OperandForm::AxisAngle) {
        axis = draw.axis();
        p.axis = axis;
        p.angle = draw.angle(draw.range().angles, true);
    } else {
        const Quaternion q = draw.rotation_by_at_most_half_a_turn();
        axis = q.vector();
        p.quaternions = {q};
    }
    p.vector = draw.vector();
    // A vector along the axis does not move: nothing to compute.
    if (cross(axis, *p.vector).is_zero()) return std::nullopt;
    return p;
}

std::optional<Problem> compose_candidate(Kind kind, OperandForm, DrawContext& draw) {
    const auto axis = [&] {
        if (!draw.range().compose.coordinate_axes) return draw.axis();
        const auto n = draw.rng().uniform(0, 2);
        return Vec3{Number(n == 0 ? 1 : 0), Number(n == 1 ? 1 : 0), Number(n == 2 ? 1 : 0)};
    };
    Problem p;
    p.kind = kind;
    p.axis = axis();
    p.angle = draw.angle(draw.range().angles, true);
    p.axis2 = axis();
    p.angle2 = draw.angle(draw.range().angles, true);
    // About one axis the turns simply add: nothing to compose.
    if (cross(*p.axis, *p.axis2).is_zero()) return std::nullopt;
    return p;
}

std::optional<Problem> from_matrix_candidate(Kind kind, OperandForm, DrawContext& draw) {
    Problem p;
    p.kind = kind;
    p.matrix = rotation_matrix(draw.rotation_by_at_most_half_a_turn());
    return p;
}

std::optional<Problem> axis_angle_candidate(Kind kind, OperandForm, DrawContext& draw) {
    const AxisAngleRange& range = draw.range().axis_angle;
    Problem p;
    p.kind = kind;
    // Any quaternion of the level's components: normalized first, w of either sign, θ a decimal
    // unless w/L(q) is a special cosine.
    if (draw.rng().chance(range.general_percent)) {
        p.quaternions = {draw.quaternion()};
        if (p.quaternions[0].vector().is_zero()) return std::nullopt;
        return p;
    }
    const Vec3 axis = draw.axis();
    const Angle angle = draw.angle(draw.range().angles, true);
    Quaternion q = rotation_quaternion(axis, angle);
    // The key writes operands exactly: a q with no exact form (cos 2.5°) is no exercise.
    if (!is_exact(q)) return std::nullopt;
    // −q turns alike; its w < 0 asks for the sign step (none for w = 0, a half turn).
    if (draw.rng().chance(range.negated_percent)) q = -q;
    // k·q with N(q) = k² asks for the normalization first.
    if (draw.rng().chance(range.scaled_percent)) q = Number(draw.rng().uniform(2, 3)) * q;
    p.quaternions = {q};
    return p;
}

std::optional<Problem> matrix_candidate(Kind kind, OperandForm, DrawContext& draw) {
    Problem p;
    p.kind = kind;
    p.quaternions = {draw.rotation_by_at_most_half_a_turn()};
    return p;
}

} // namespace qtutor::generators
