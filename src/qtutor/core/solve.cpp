#include "qtutor/core/solve.hpp"

#include <string>

#include "qtutor/core/errors.hpp"
#include "qtutor/core/kind.hpp"
#include "qtutor/core/solvers/angle_between.hpp"
#include "qtutor/core/solvers/conjugate.hpp"
#include "qtutor/core/solvers/dot.hpp"
#include "qtutor/core/solvers/exponential.hpp"
#include "qtutor/core/solvers/inverse.hpp"
#include "qtutor/core/solvers/linear_combination.hpp"
#include "qtutor/core/solvers/norm.hpp"
#include "qtutor/core/solvers/parts.hpp"
#include "qtutor/core/solvers/product.hpp"
#include "qtutor/core/solvers/rotate_vector.hpp"
#include "qtutor/core/solvers/rotation_matrix.hpp"
#include "qtutor/core/solvers/rotation_quaternion.hpp"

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

Solution dispatch(const Problem& p) {
    using namespace solvers;
    switch (p.kind) {
        case Kind::Parts: require_quaternions(p, 1); return solve_parts(p.quaternions[0]);
        case Kind::FromParts:
            require_scalars(p, 1);
            require_vector(p);
            return solve_from_parts(p.scalars[0], *p.vector);
        case Kind::Norm: require_quaternions(p, 1); return solve_norm(p.quaternions[0]);
        case Kind::Length: require_quaternions(p, 1); return solve_length(p.quaternions[0]);
        case Kind::Normalize: require_quaternions(p, 1); return solve_normalize(p.quaternions[0]);
        case Kind::Conjugate: require_quaternions(p, 1); return solve_conjugate(p.quaternions[0]);
        case Kind::Inverse: require_quaternions(p, 1); return solve_inverse(p.quaternions[0]);
        case Kind::Dot: require_quaternions(p, 2); return solve_dot(p.quaternions[0], p.quaternions[1]);
        case Kind::Add: require_quaternions(p, 2); return solve_add(p.quaternions[0], p.quaternions[1]);
        case Kind::Combine:
            require_scalars(p, 2);
            require_quaternions(p, 2);
            return solve_combine(p.scalars[0], p.quaternions[0], p.scalars[1], p.quaternions[1]);
        case Kind::Product: require_quaternions(p, 2); return solve_product(p.quaternions[0], p.quaternions[1]);
        case Kind::Rotation: require_axis_angle(p); return solve_rotation(*p.axis, *p.angle);
        case Kind::Angle: require_quaternions(p, 2); return solve_angle(p.quaternions[0], p.quaternions[1]);
        case Kind::Exp: require_axis_angle(p); return solve_exp(*p.axis, *p.angle);
        case Kind::Vector: require_vector(p); return solve_vector(*p.vector);
        case Kind::Rotate:
            require_vector(p);
            if (!p.quaternions.empty()) {
                if (p.axis || p.angle) throw MathError("rotate takes either a quaternion or an axis and an angle, not both");
                require_quaternions(p, 1);
                return solve_rotate(p.quaternions[0], *p.vector);
            }
            if (!p.axis && !p.angle) throw MathError("rotate needs a quaternion, or an axis and an angle");
            require_axis_angle(p);
            return solve_rotate(*p.axis, *p.angle, *p.vector);
        case Kind::Matrix: require_quaternions(p, 1); return solve_matrix(p.quaternions[0]);
        case Kind::Rodrigues: require_axis_angle(p); return solve_rodrigues(*p.axis, *p.angle);
    }
    throw MathError("unknown kind of problem");
}

} // namespace

Solution solve(const Problem& problem) {
    Solution solution = dispatch(problem);
    solution.problem = problem;
    return solution;
}

} // namespace qtutor
