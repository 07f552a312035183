#include "qtutor/core/solve/parts.hpp"

#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/literals.hpp"
#include "qtutor/core/solve/names.hpp"

namespace qtutor::solvers {

namespace {

// [a, x, y, z] with symbol components.
Expr symbolic_quaternion() {
    return ex::quaternion({names::scalar("a"), names::scalar("x"), names::scalar("y"), names::scalar("z")});
}

Expr symbolic_vector() { return ex::vector({names::scalar("x"), names::scalar("y"), names::scalar("z")}); }

} // namespace

Solution solve_parts(const Quaternion& q) {
    const Expr a = names::scalar("a");
    const Expr v = names::arrow("v");
    Solution s;
    s.given = ex::list({given_quaternion(names::q(), q)});
    s.steps.push_back(step("parts.form", ex::equals({names::q(), symbolic_quaternion(), ex::quaternion({a, v})})));
    s.steps.push_back(step("parts.real", named(a, ex::num(q.w))));
    s.steps.push_back(step("parts.vector", chain({v, symbolic_vector(), vector_literal(q.vector())})));
    s.answer = make_answer(AnswerShape::Parts, values_of(q), {},
                           ex::list({named(a, ex::num(q.w)), named(v, vector_literal(q.vector()))}));
    return s;
}

Solution solve_from_parts(const Number& real, const Vec3& v) {
    const Quaternion q = Quaternion::from_parts(real, v);
    const Expr v_name = names::arrow("v");
    Solution s;
    s.given = ex::list({named(names::scalar("a"), ex::num(real)), named(v_name, vector_literal(v))});
    s.steps.push_back(step("from_parts.bracket", chain({names::q(), symbolic_quaternion(), quaternion_literal(q)})));
    s.steps.push_back(step("from_parts.ijk", chain({names::q(), ijk_form(real, v)})));
    s.steps.push_back(step("from_parts.vector_form",
                           chain({names::q(), ex::sum({ex::num(real), v_name}), ex::quaternion({ex::num(real), v_name})})));
    s.answer = make_answer(AnswerShape::Quaternion, values_of(q), {}, named(names::q(), quaternion_literal(q)));
    return s;
}

Solution solve_vector(const Vec3& v) {
    const Quaternion q = Quaternion::pure(v);
    const Expr v_name = names::arrow("v");
    Solution s;
    s.given = ex::list({named(v_name, vector_literal(v))});
    s.steps.push_back(step("vector.pure", chain({names::q("v"), ex::quaternion({ex::num(0), v_name}),
                                                 ex::quaternion({ex::num(0), vector_literal(v)}),
                                                 quaternion_literal(q)})));
    s.answer = make_answer(AnswerShape::Quaternion, values_of(q), {}, named(names::q("v"), quaternion_literal(q)));
    return s;
}

} // namespace qtutor::solvers
