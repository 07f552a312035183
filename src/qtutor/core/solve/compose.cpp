#include "qtutor/core/solve/compose.hpp"

#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/literals.hpp"
#include "qtutor/core/solve/names.hpp"
#include "qtutor/core/solve/product.hpp"
#include "qtutor/core/solve/rotation_quaternion.hpp"

namespace qtutor::solvers {

Solution solve_compose(const Vec3& axis1, const Angle& angle1, const Vec3& axis2, const Angle& angle2) {
    const Expr q = names::q();
    const Expr q1 = names::q("1");
    const Expr q2 = names::q("2");
    const Expr order = ex::product({q2, q1});

    Solution s;
    s.given = ex::list({named(ex::sym("theta", Decoration::None, "1"), degrees_of(angle1)),
                        named(names::arrow("v", "1"), vector_literal(axis1)),
                        named(ex::sym("theta", Decoration::None, "2"), degrees_of(angle2)),
                        named(names::arrow("v", "2"), vector_literal(axis2))});
    s.steps.push_back(step("compose.formula", ex::equals({q, order})));

    RotationWork first = rotation_steps(axis1, angle1);
    s.steps.push_back(step("compose.first_rotation", named(q1, quaternion_literal(first.value)), std::move(first.steps)));
    RotationWork second = rotation_steps(axis2, angle2);
    s.steps.push_back(step("compose.second_rotation", named(q2, quaternion_literal(second.value)), std::move(second.steps)));

    ProductWork product = product_steps(second.value, first.value, order);
    s.steps.push_back(step("compose.product", named(order, quaternion_literal(product.value)), std::move(product.steps)));

    s.answer = make_answer(AnswerShape::Quaternion, values_of(product.value), {},
                           ex::equals({q, order, quaternion_literal(product.value)}));
    return s;
}

} // namespace qtutor::solvers
