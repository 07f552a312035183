#include "qtutor/core/solve/kind_solvers.hpp"

#include <string_view>

#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/math/trig.hpp"
#include "qtutor/core/solve/angle_between.hpp"
#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/axis_angle.hpp"
#include "qtutor/core/solve/compose.hpp"
#include "qtutor/core/solve/conjugate.hpp"
#include "qtutor/core/solve/dot.hpp"
#include "qtutor/core/solve/exponential.hpp"
#include "qtutor/core/solve/from_matrix.hpp"
#include "qtutor/core/solve/inverse.hpp"
#include "qtutor/core/solve/linear_combination.hpp"
#include "qtutor/core/solve/norm.hpp"
#include "qtutor/core/solve/parts.hpp"
#include "qtutor/core/solve/product.hpp"
#include "qtutor/core/solve/rotate_vector.hpp"
#include "qtutor/core/solve/rotation_matrix.hpp"
#include "qtutor/core/solve/rotation_quaternion.hpp"
#include "qtutor/core/solve/units.hpp"

namespace qtutor::solvers {

namespace {

// q itself when it is a unit quaternion, else q/L(q), as the rotation solvers do;
// the zero quaternion is refused as the kind's solver refuses it.
Quaternion unit_of(const Quaternion& q, Kind kind, std::string_view operand = {}) {
    refuse_zero_quaternion(q, kind, operand);
    return norm_squared(q) == Number(1) ? q : normalized(q);
}

// The answer of solve_answer, in the kind's shape: no display.
Answer answer_of(const Problem& p, std::vector<Number> values, Forms forms = {}) {
    return make_answer(kind_info(p.kind).answer, std::move(values), std::move(forms), {});
}

// The rotation of rotate: the given quaternion (normalized), or that of the axis and angle.
Quaternion rotation_of(const Problem& p) {
    return p.quaternions.empty() ? rotation_quaternion(*p.axis, *p.angle) : unit_of(p.quaternions[0], Kind::Rotate);
}

} // namespace

// Each answer gives the values and forms of its solution's answer, from the plain
// computations (quaternion.hpp, rotation.hpp).

Solution parts_solution(const Problem& p) { return solve_parts(p.quaternions[0]); }
Answer parts_answer(const Problem& p) { return answer_of(p, values_of(p.quaternions[0])); }

Solution from_parts_solution(const Problem& p) { return solve_from_parts(p.scalars[0], *p.vector); }
Answer from_parts_answer(const Problem& p) {
    return answer_of(p, values_of(Quaternion::from_parts(p.scalars[0], *p.vector)));
}

Solution norm_solution(const Problem& p) { return solve_norm(p.quaternions[0]); }
Answer norm_answer(const Problem& p) { return answer_of(p, {norm_squared(p.quaternions[0])}); }

Solution length_solution(const Problem& p) { return solve_length(p.quaternions[0]); }
Answer length_answer(const Problem& p) { return answer_of(p, {length(p.quaternions[0])}); }

Solution normalize_solution(const Problem& p) { return solve_normalize(p.quaternions[0]); }
Answer normalize_answer(const Problem& p) {
    const Quaternion& q = p.quaternions[0];
    refuse_zero_quaternion(q, Kind::Normalize);
    const Quaternion unit = normalized(q);
    return answer_of(p, values_of(unit), normalized_forms(unit, length(q)));
}

Solution conjugate_solution(const Problem& p) { return solve_conjugate(p.quaternions[0]); }
Answer conjugate_answer(const Problem& p) { return answer_of(p, values_of(conjugate(p.quaternions[0]))); }

Solution inverse_solution(const Problem& p) { return solve_inverse(p.quaternions[0]); }
Answer inverse_answer(const Problem& p) {
    refuse_zero_quaternion(p.quaternions[0], Kind::Inverse);
    return answer_of(p, values_of(inverse(p.quaternions[0])));
}

Solution dot_solution(const Problem& p) { return solve_dot(p.quaternions[0], p.quaternions[1]); }
Answer dot_answer(const Problem& p) {
    const auto& q = p.quaternions;
    const auto a = values_of(q[0]);
    const auto b = values_of(q[1]);
    return answer_of(p, {dot(q[0], q[1])}, {dot_form(a, guessed_forms(a), b, guessed_forms(b))});
}

Solution add_solution(const Problem& p) { return solve_add(p.quaternions[0], p.quaternions[1]); }
Answer add_answer(const Problem& p) { return answer_of(p, values_of(p.quaternions[0] + p.quaternions[1])); }

Solution combine_solution(const Problem& p) {
    return solve_combine(p.scalars[0], p.quaternions[0], p.scalars[1], p.quaternions[1]);
}
Answer combine_answer(const Problem& p) {
    return answer_of(p, values_of(p.scalars[0] * p.quaternions[0] + p.scalars[1] * p.quaternions[1]));
}

Solution product_solution(const Problem& p) { return solve_product(p.quaternions[0], p.quaternions[1]); }
Answer product_answer(const Problem& p) { return answer_of(p, values_of(p.quaternions[0] * p.quaternions[1])); }

Solution rotation_solution(const Problem& p) { return solve_rotation(*p.axis, *p.angle); }
Answer rotation_answer(const Problem& p) { return answer_of(p, values_of(rotation_quaternion(*p.axis, *p.angle))); }

Solution angle_solution(const Problem& p) { return solve_angle(p.quaternions[0], p.quaternions[1]); }
Answer angle_answer(const Problem& p) {
    const Quaternion u1 = unit_of(p.quaternions[0], Kind::Angle, "1");
    const Quaternion u2 = unit_of(p.quaternions[1], Kind::Angle, "2");
    return answer_of(p, {acos_of(dot(u1, u2)).degrees});
}

Solution exp_solution(const Problem& p) { return solve_exp(*p.axis, *p.angle); }

Solution vector_solution(const Problem& p) { return solve_vector(*p.vector); }
Answer vector_answer(const Problem& p) { return answer_of(p, values_of(Quaternion::pure(*p.vector))); }

Solution rotate_solution(const Problem& p) {
    return p.quaternions.empty() ? solve_rotate(*p.axis, *p.angle, *p.vector) : solve_rotate(p.quaternions[0], *p.vector);
}
Answer rotate_answer(const Problem& p) { return answer_of(p, values_of(rotate(rotation_of(p), *p.vector))); }

Solution matrix_solution(const Problem& p) { return solve_matrix(p.quaternions[0]); }
Answer matrix_answer(const Problem& p) {
    return answer_of(p, values_of(rotation_matrix(unit_of(p.quaternions[0], Kind::Matrix))));
}

Solution rodrigues_solution(const Problem& p) { return solve_rodrigues(*p.axis, *p.angle); }
Answer rodrigues_answer(const Problem& p) { return answer_of(p, values_of(rodrigues_matrix(*p.axis, *p.angle))); }

Solution units_solution(const Problem& p) { return solve_units(p.units); }
Answer units_answer(const Problem& p) { return answer_of(p, values_of(units_product(p.units))); }

Solution compose_solution(const Problem& p) { return solve_compose(*p.axis, *p.angle, *p.axis2, *p.angle2); }
Answer compose_answer(const Problem& p) {
    return answer_of(p, values_of(rotation_quaternion(*p.axis2, *p.angle2) * rotation_quaternion(*p.axis, *p.angle)));
}

Solution from_matrix_solution(const Problem& p) { return solve_from_matrix(*p.matrix); }
Answer from_matrix_answer(const Problem& p) {
    require_rotation_matrix(*p.matrix);
    return answer_of(p, values_of(quaternion_of_matrix(*p.matrix)));
}

Solution axis_angle_solution(const Problem& p) { return solve_axis_angle(p.quaternions[0]); }
Answer axis_angle_answer(const Problem& p) {
    refuse_zero_quaternion(p.quaternions[0], Kind::AxisAngle);
    const AxisAndAngle result = rotation_axis_angle(p.quaternions[0]);
    std::vector<Number> values = values_of(result.axis);
    Forms forms = guessed_forms(values);
    values.push_back(result.angle.degrees);
    forms.push_back(NumberForm::Textbook);
    return answer_of(p, std::move(values), std::move(forms));
}

} // namespace qtutor::solvers
