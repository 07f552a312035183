#include "qtutor/core/solve/norm.hpp"

#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/names.hpp"

namespace qtutor::solvers {

Step norm_step(const Quaternion& q, const Expr& name) {
    std::vector<Expr> squares;
    std::vector<Expr> values;
    for (const auto& c : q.components()) {
        squares.push_back(squared(c));
        values.push_back(ex::num(c * c));
    }
    return step("norm.sum_of_squares",
                chain({names::norm_of(name), ex::sum(std::move(squares)), ex::sum(std::move(values)),
                       ex::num(norm_squared(q))}));
}

Step length_step(const Quaternion& q, const Expr& name) {
    std::vector<Expr> items{names::length_of(name), ex::sqrt(names::norm_of(name))};
    for (auto& item : root_items(norm_squared(q), length(q))) items.push_back(std::move(item));
    return step("length.root", chain(std::move(items)));
}

Forms normalized_forms(const Quaternion& unit, const Number& length) {
    // Dividing by an irrational L(q) leaves the root in the denominator, as the chapter writes it.
    const bool root_divisor = !(length.is_exact() && length.exact().is_rational());
    Forms forms;
    for (const auto& c : unit.components()) forms.push_back(root_divisor ? root_form(c) : NumberForm::Textbook);
    return forms;
}

Normalization normalization(const Quaternion& q, const Expr& name, const Expr& result_name) {
    refuse_zero_quaternion(q, Kind::Normalize);
    const Number l = length(q);
    Normalization result;
    result.value = normalized(q);
    result.forms = normalized_forms(result.value, l);
    result.steps.push_back(norm_step(q, name));
    result.steps.push_back(length_step(q, name));
    result.steps.push_back(step("normalize.divide",
                                chain({result_name, ex::frac(name, ex::sqrt(names::norm_of(name))),
                                       ex::frac(name, names::length_of(name)), ex::frac(name, ex::num(l)),
                                       quaternion_literal(result.value, result.forms)})));
    return result;
}

Solution solve_norm(const Quaternion& q) {
    Solution s;
    s.given = ex::list({given_quaternion(names::q(), q)});
    s.steps.push_back(norm_step(q, names::q()));
    const Number n = norm_squared(q);
    s.answer = make_answer(AnswerShape::Scalar, {n}, {}, named(names::norm_of(names::q()), ex::num(n)));
    return s;
}

Solution solve_length(const Quaternion& q) {
    Solution s;
    s.given = ex::list({given_quaternion(names::q(), q)});
    s.steps.push_back(norm_step(q, names::q()));
    s.steps.push_back(length_step(q, names::q()));
    const Number l = length(q);
    s.answer = make_answer(AnswerShape::Scalar, {l}, {}, named(names::length_of(names::q()), ex::num(l)));
    return s;
}

Solution solve_normalize(const Quaternion& q) {
    Solution s;
    s.given = ex::list({given_quaternion(names::q(), q)});
    Normalization n = normalization(q, names::q(), names::q("n"));
    s.steps = std::move(n.steps);
    s.answer = make_answer(AnswerShape::Quaternion, values_of(n.value), n.forms,
                           named(names::q("n"), quaternion_literal(n.value, n.forms)));
    return s;
}

} // namespace qtutor::solvers
