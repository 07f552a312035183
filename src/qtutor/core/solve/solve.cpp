#include "qtutor/core/solve/solve.hpp"

#include <string>
#include <string_view>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/math/trig.hpp"
#include "qtutor/core/solve/angle_between.hpp"
#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/conjugate.hpp"
#include "qtutor/core/solve/dot.hpp"
#include "qtutor/core/solve/exponential.hpp"
#include "qtutor/core/solve/inverse.hpp"
#include "qtutor/core/solve/linear_combination.hpp"
#include "qtutor/core/solve/literals.hpp"
#include "qtutor/core/solve/norm.hpp"
#include "qtutor/core/solve/parts.hpp"
#include "qtutor/core/solve/product.hpp"
#include "qtutor/core/solve/rotate_vector.hpp"
#include "qtutor/core/solve/rotation_matrix.hpp"
#include "qtutor/core/solve/rotation_quaternion.hpp"

namespace qtutor {

namespace {

std::string kind_name(const Problem& p) { return std::string(kind_info(p.kind).name); }

std::string count_of(std::size_t n, const std::string& what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

void require_quaternions(const Problem& p, std::size_t count) {
    if (p.quaternions.size() != count) {
        throw MathError(kind_name(p) + " needs " + count_of(count, "quaternion") + ", got " +
                        std::to_string(p.quaternions.size()));
    }
}

void require_scalars(const Problem& p, std::size_t count) {
    if (p.scalars.size() != count) {
        throw MathError(kind_name(p) + " needs " + count_of(count, "number") + ", got " + std::to_string(p.scalars.size()));
    }
}

void require_vector(const Problem& p) {
    if (!p.vector) throw MathError(kind_name(p) + " needs a vector");
}

void require_axis_angle(const Problem& p) {
    if (!p.axis) throw MathError(kind_name(p) + " needs a rotation axis");
    if (!p.angle) throw MathError(kind_name(p) + " needs an angle");
}

// Throws MathError unless the problem has the operands its kind needs.
void require_operands(const Problem& p) {
    switch (p.kind) {
        case Kind::Parts:
        case Kind::Norm:
        case Kind::Length:
        case Kind::Normalize:
        case Kind::Conjugate:
        case Kind::Inverse:
        case Kind::Matrix: require_quaternions(p, 1); return;
        case Kind::Dot:
        case Kind::Add:
        case Kind::Product:
        case Kind::Angle: require_quaternions(p, 2); return;
        case Kind::FromParts:
            require_scalars(p, 1);
            require_vector(p);
            return;
        case Kind::Combine:
            require_scalars(p, 2);
            require_quaternions(p, 2);
            return;
        case Kind::Rotation:
        case Kind::Exp:
        case Kind::Rodrigues: require_axis_angle(p); return;
        case Kind::Vector: require_vector(p); return;
        case Kind::Rotate:
            require_vector(p);
            if (!p.quaternions.empty()) {
                if (p.axis || p.angle) throw MathError("rotate takes either a quaternion or an axis and an angle, not both");
                require_quaternions(p, 1);
                return;
            }
            if (!p.axis && !p.angle) throw MathError("rotate needs a quaternion, or an axis and an angle");
            require_axis_angle(p);
            return;
    }
    throw MathError("unknown kind of problem");
}

// A problem whose operands require_operands accepted.
Solution dispatch(const Problem& p) {
    using namespace solvers;
    const auto& q = p.quaternions;
    switch (p.kind) {
        case Kind::Parts: return solve_parts(q[0]);
        case Kind::FromParts: return solve_from_parts(p.scalars[0], *p.vector);
        case Kind::Norm: return solve_norm(q[0]);
        case Kind::Length: return solve_length(q[0]);
        case Kind::Normalize: return solve_normalize(q[0]);
        case Kind::Conjugate: return solve_conjugate(q[0]);
        case Kind::Inverse: return solve_inverse(q[0]);
        case Kind::Dot: return solve_dot(q[0], q[1]);
        case Kind::Add: return solve_add(q[0], q[1]);
        case Kind::Combine: return solve_combine(p.scalars[0], q[0], p.scalars[1], q[1]);
        case Kind::Product: return solve_product(q[0], q[1]);
        case Kind::Rotation: return solve_rotation(*p.axis, *p.angle);
        case Kind::Angle: return solve_angle(q[0], q[1]);
        case Kind::Exp: return solve_exp(*p.axis, *p.angle);
        case Kind::Vector: return solve_vector(*p.vector);
        case Kind::Rotate:
            return q.empty() ? solve_rotate(*p.axis, *p.angle, *p.vector) : solve_rotate(q[0], *p.vector);
        case Kind::Matrix: return solve_matrix(q[0]);
        case Kind::Rodrigues: return solve_rodrigues(*p.axis, *p.angle);
    }
    throw MathError("unknown kind of problem");
}

// q itself when it is a unit quaternion, else q/L(q), as the rotation solvers do;
// the zero quaternion is refused as the kind's solver refuses it.
Quaternion unit_of(const Quaternion& q, Kind kind, std::string_view operand = {}) {
    solvers::refuse_zero_quaternion(q, kind, operand);
    return norm_squared(q) == Number(1) ? q : normalized(q);
}

// The answer of solve_answer: no display.
Answer answer_of(AnswerShape shape, std::vector<Number> values, solvers::Forms forms = {}) {
    return solvers::make_answer(shape, std::move(values), std::move(forms), {});
}

// The same values and forms as dispatch(p).answer, from the plain computations
// (quaternion.hpp, rotation.hpp); test_solve_answer holds the two together.
Answer dispatch_answer(const Problem& p) {
    using solvers::values_of;
    const auto& q = p.quaternions;
    switch (p.kind) {
        case Kind::Parts: return answer_of(AnswerShape::Parts, values_of(q[0]));
        case Kind::FromParts: return answer_of(AnswerShape::Quaternion, values_of(Quaternion::from_parts(p.scalars[0], *p.vector)));
        case Kind::Norm: return answer_of(AnswerShape::Scalar, {norm_squared(q[0])});
        case Kind::Length: return answer_of(AnswerShape::Scalar, {length(q[0])});
        case Kind::Normalize: {
            solvers::refuse_zero_quaternion(q[0], Kind::Normalize);
            const Quaternion unit = normalized(q[0]);
            return answer_of(AnswerShape::Quaternion, values_of(unit), solvers::normalized_forms(unit, length(q[0])));
        }
        case Kind::Conjugate: return answer_of(AnswerShape::Quaternion, values_of(conjugate(q[0])));
        case Kind::Inverse:
            solvers::refuse_zero_quaternion(q[0], Kind::Inverse);
            return answer_of(AnswerShape::Quaternion, values_of(inverse(q[0])));
        case Kind::Dot: {
            const auto a = values_of(q[0]);
            const auto b = values_of(q[1]);
            return answer_of(AnswerShape::Scalar, {dot(q[0], q[1])},
                             {solvers::dot_form(a, solvers::guessed_forms(a), b, solvers::guessed_forms(b))});
        }
        case Kind::Add: return answer_of(AnswerShape::Quaternion, values_of(q[0] + q[1]));
        case Kind::Combine: return answer_of(AnswerShape::Quaternion, values_of(p.scalars[0] * q[0] + p.scalars[1] * q[1]));
        case Kind::Product: return answer_of(AnswerShape::Quaternion, values_of(q[0] * q[1]));
        case Kind::Rotation:
        case Kind::Exp: return answer_of(AnswerShape::Quaternion, values_of(rotation_quaternion(*p.axis, *p.angle)));
        case Kind::Angle: {
            const Quaternion u1 = unit_of(q[0], Kind::Angle, "1");
            const Quaternion u2 = unit_of(q[1], Kind::Angle, "2");
            return answer_of(AnswerShape::Angle, {acos_of(dot(u1, u2)).degrees});
        }
        case Kind::Vector: return answer_of(AnswerShape::Quaternion, values_of(Quaternion::pure(*p.vector)));
        case Kind::Rotate: {
            const Quaternion rotation = q.empty() ? rotation_quaternion(*p.axis, *p.angle)
                                                  : unit_of(q[0], Kind::Rotate);
            return answer_of(AnswerShape::Vector, values_of(rotate(rotation, *p.vector)));
        }
        case Kind::Matrix:
            return answer_of(AnswerShape::Matrix,
                             values_of(rotation_matrix(unit_of(q[0], Kind::Matrix))));
        case Kind::Rodrigues: return answer_of(AnswerShape::Matrix, values_of(rodrigues_matrix(*p.axis, *p.angle)));
    }
    throw MathError("unknown kind of problem");
}

} // namespace

Solution solve(const Problem& problem) {
    require_operands(problem);
    Solution solution = dispatch(problem);
    solution.problem = problem;
    return solution;
}

Answer solve_answer(const Problem& problem) {
    require_operands(problem);
    return dispatch_answer(problem);
}

} // namespace qtutor
