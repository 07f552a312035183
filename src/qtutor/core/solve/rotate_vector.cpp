#include "qtutor/core/solve/rotate_vector.hpp"

#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/conjugate.hpp"
#include "qtutor/core/solve/names.hpp"
#include "qtutor/core/solve/norm.hpp"
#include "qtutor/core/solve/product.hpp"
#include "qtutor/core/solve/rotation_quaternion.hpp"

namespace qtutor::solvers {

namespace {

// q[0, u⃗]q̃ written with the given names of q and q̃.
Expr sandwich(const Expr& q, const Expr& q_tilde) {
    return ex::product({q, ex::quaternion({ex::num(0), names::arrow("u")}), q_tilde});
}

// The steps after q is known: [0, u⃗], q̃, both products, the vector part.
Solution rotate_with(const Quaternion& q, const std::string& subscript, Step quaternion_step, Expr given,
                     const Vec3& u) {
    const Expr q_name = names::q(subscript);
    const Expr q_tilde = names::q_tilde(subscript);
    const Expr u_name = names::arrow("u");
    const Expr image = names::arrow("u", {}, "'");
    const Expr q_image = names::q("u'");
    const Quaternion pure = Quaternion::pure(u);
    const Quaternion conj = conjugate(q);

    Solution s;
    s.given = std::move(given);
    s.steps.push_back(step("rotate.formula", ex::equals({q_image, sandwich(names::q(), names::q_tilde())})));
    s.steps.push_back(std::move(quaternion_step));
    s.steps.push_back(step("rotate.pure", chain({ex::quaternion({ex::num(0), u_name}),
                                                 ex::quaternion({ex::num(0), vector_literal(u)}),
                                                 quaternion_literal(pure)})));
    s.steps.push_back(conjugate_step(q, q_tilde));

    const Expr first_name = ex::product({q_name, ex::quaternion({ex::num(0), u_name})});
    ProductWork first = product_steps(q, pure, first_name);
    s.steps.push_back(step("rotate.first_product", named(first_name, quaternion_literal(first.value)),
                           std::move(first.steps)));

    const Expr second_name = ex::product({ex::paren(first_name), q_tilde});
    ProductWork second = product_steps(first.value, conj, second_name);
    s.steps.push_back(step("rotate.second_product", named(second_name, quaternion_literal(second.value)),
                           std::move(second.steps)));

    const Vec3 result = second.value.vector();
    const Expr result_literal = quaternion_literal(second.value);
    const Expr image_literal = vector_literal(result);
    s.steps.push_back(step("rotate.vector_part",
                           ex::chain({q_image, result_literal, image, image_literal},
                                     {link_to(result_literal), Relation::Implies, link_to(image_literal)})));
    s.answer = make_answer(AnswerShape::Vector, values_of(rotate(q, u)), {}, named(image, image_literal));
    return s;
}

} // namespace

Solution solve_rotate(const Quaternion& q, const Vec3& u) {
    refuse_zero_quaternion(q, Kind::Rotate);
    Expr given = ex::list({given_quaternion(names::q(), q), named(names::arrow("u"), vector_literal(u))});
    if (norm_squared(q) == Number(1)) {
        Step given_step = step("rotate.quaternion_given", given_quaternion(names::q(), q), {norm_step(q, names::q())});
        return rotate_with(q, {}, std::move(given_step), std::move(given), u);
    }
    Normalization n = normalization(q, names::q(), names::q("n"));
    Step normalize_step = step("rotate.normalize_quaternion", named(names::q("n"), quaternion_literal(n.value, n.forms)),
                               std::move(n.steps));
    return rotate_with(n.value, "n", std::move(normalize_step), std::move(given), u);
}

Solution solve_rotate(const Vec3& axis, const Angle& angle, const Vec3& u) {
    RotationWork work = rotation_steps(axis, angle);
    Step rotation_step = step("rotate.rotation_quaternion", named(names::q(), quaternion_literal(work.value)),
                              std::move(work.steps));
    Expr given = ex::list({given_angle(angle), named(names::arrow("v"), vector_literal(axis)),
                           named(names::arrow("u"), vector_literal(u))});
    return rotate_with(work.value, {}, std::move(rotation_step), std::move(given), u);
}

} // namespace qtutor::solvers
