#include "qtutor/core/solve/axis_angle.hpp"

#include <utility>
#include <vector>

#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/math/trig.hpp"
#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/names.hpp"
#include "qtutor/core/solve/norm.hpp"

namespace qtutor::solvers {

Solution solve_axis_angle(const Quaternion& q) {
    // Refuses the zero quaternion and θ = 0 before any step is written.
    refuse_zero_quaternion(q, Kind::AxisAngle);
    const AxisAndAngle result = rotation_axis_angle(q);
    Solution s;
    s.given = ex::list({given_quaternion(names::q(), q)});

    Expr name = names::q();
    Quaternion unit = q;
    Forms forms = guessed_forms(values_of(q));
    if (!(norm_squared(q) == Number(1))) {
        const Expr hat = names::hat("q");
        Normalization n = normalization(q, name, hat);
        s.steps.push_back(step("axis_angle.normalize", {}, std::move(n.steps)));
        name = hat;
        unit = n.value;
        forms = n.forms;
    }
    if (unit.w.sign() < 0) {
        unit = -unit;
        s.steps.push_back(step("axis_angle.negate", named(ex::neg(name), quaternion_literal(unit, forms))));
        name = ex::neg(name);
    }
    const NumberForm w_form = forms.empty() ? NumberForm::Textbook : forms[0];
    const Forms vector_forms = forms.empty() ? Forms{} : Forms(forms.begin() + 1, forms.end());
    const Expr w = names::scalar("w");
    const Expr v = names::arrow("v");
    s.steps.push_back(step("axis_angle.components",
                           ex::list({named(w, ex::num(unit.w, w_form)), named(v, vector_literal(unit.vector(), vector_forms))})));

    // θ = 2·acos(w).
    const Angle half = result.angle.half();
    s.steps.push_back(step("axis_angle.angle",
                           chain({names::theta(), ex::product({ex::num(2), ex::apply(Function::Acos, w)}),
                                  ex::product({ex::num(2), ex::apply(Function::Acos, ex::num(unit.w, w_form))}),
                                  ex::product({ex::num(2), degrees_of(half)}, ProductStyle::Dot), degrees_of(result.angle)})));

    // sin(θ/2) = √(1 − w²), which is L(v⃗) for a unit q.
    const Number square = Number(1) - unit.w * unit.w;
    const Number half_sin = exact_or_approximate_sqrt(square);
    const Expr sin_half = ex::apply(Function::Sin, names::half_theta());
    s.steps.push_back(step("axis_angle.half_sin",
                           chain({sin_half, ex::sqrt(ex::sum({ex::num(1), ex::neg(ex::power(w, ex::num(2)))})),
                                  ex::sqrt(ex::sum({ex::num(1), ex::neg(squared(unit.w, w_form))})),
                                  ex::sqrt(ex::num(square)), ex::num(half_sin)})));

    // v̂ = v⃗/sin(θ/2).
    const Forms axis_forms = guessed_forms(values_of(result.axis));
    const Expr axis_literal = vector_literal(result.axis, axis_forms);
    s.steps.push_back(step("axis_angle.axis", chain({names::hat("v"), ex::frac(v, sin_half),
                                                     ex::frac(vector_literal(unit.vector(), vector_forms), ex::num(half_sin)),
                                                     axis_literal})));
    s.notes.push_back(step("axis_angle.note.same_rotation"));

    std::vector<Number> values = values_of(result.axis);
    values.push_back(result.angle.degrees);
    Forms answer_forms = axis_forms;
    answer_forms.push_back(NumberForm::Textbook);
    s.answer = make_answer(AnswerShape::AxisAngle, std::move(values), std::move(answer_forms),
                           ex::list({named(names::hat("v"), axis_literal), named(names::theta(), degrees_of(result.angle))}));
    return s;
}

} // namespace qtutor::solvers
