// Candidates of the rotation kinds: sections 6–10.
#include <stdexcept>

#include "qtutor/core/generate/kind_generators.hpp"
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

// The two quaternions of an `angle` exercise, or nothing when they are parallel
// (equal, negatives or multiples of each other: the angle says nothing) or, for
// special_result, when the angle is not a multiple of 15°.
std::optional<Problem> angle_candidate(DrawContext& draw) {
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
    p.kind = Kind::Angle;
    p.quaternions = {q1, q2};
    return p;
}

} // namespace

std::optional<Problem> rotation_candidate(Kind kind, OperandForm form, DrawContext& draw) {
    const DifficultyRange& range = draw.range();
    switch (kind) {
        case Kind::Rotation:
        case Kind::Exp: {
            // Both write q = [cos(θ/2), v̂ sin(θ/2)].
            const Vec3 axis = draw.axis();
            return with_axis_angle(kind, axis, draw.angle(range.angles, true));
        }
        case Kind::Rodrigues: {
            const Vec3 axis = draw.axis();
            return with_axis_angle(kind, axis, draw.angle(range.rodrigues_angles, false));
        }
        case Kind::Angle:
            return angle_candidate(draw);
        case Kind::Rotate: {
            Problem p;
            p.kind = kind;
            Vec3 axis;
            if (form == OperandForm::AxisAngle) {
                axis = draw.axis();
                p.axis = axis;
                p.angle = draw.angle(range.angles, true);
            } else {
                const Quaternion q = draw.unit_quaternion();
                axis = q.vector();
                p.quaternions = {q};
            }
            p.vector = draw.vector();
            // A vector along the axis does not move: nothing to compute.
            if (cross(axis, *p.vector).is_zero()) return std::nullopt;
            return p;
        }
        case Kind::Matrix: {
            Problem p;
            p.kind = kind;
            p.quaternions = {draw.unit_quaternion()};
            return p;
        }
        default:
            break;
    }
    throw std::logic_error("rotation_candidate: not a rotation kind");
}

} // namespace qtutor::generators
