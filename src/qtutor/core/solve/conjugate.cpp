#include "qtutor/core/solve/conjugate.hpp"

#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/literals.hpp"
#include "qtutor/core/solve/names.hpp"

namespace qtutor::solvers {

Step conjugate_step(const Quaternion& q, const Expr& name) {
    const Expr formula = ex::quaternion({names::scalar("a"), ex::neg(names::scalar("x")), ex::neg(names::scalar("y")),
                                         ex::neg(names::scalar("z"))});
    return step("conjugate.negate_vector", chain({name, formula, quaternion_literal(conjugate(q))}));
}

Solution solve_conjugate(const Quaternion& q) {
    const Quaternion c = conjugate(q);
    Solution s;
    s.given = ex::list({given_quaternion(names::q(), q)});
    s.steps.push_back(conjugate_step(q, names::q_tilde()));
    s.answer = make_answer(AnswerShape::Quaternion, values_of(c), {}, named(names::q_tilde(), quaternion_literal(c)));
    return s;
}

} // namespace qtutor::solvers
