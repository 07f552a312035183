#include "qtutor/core/solve/angle_between.hpp"

#include <string>

#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/dot.hpp"
#include "qtutor/core/solve/names.hpp"
#include "qtutor/core/solve/norm.hpp"
#include "qtutor/core/math/trig.hpp"

namespace qtutor::solvers {

namespace {

// One input of the angle, normalized when it has to be.
struct UnitInput {
    Expr name;               // q₁, or q̂₁ after normalizing
    DotOperand operand;
    std::vector<Step> steps; // the normalization, when there was one
};

UnitInput unit_input(const Quaternion& q, const std::string& index) {
    refuse_zero_quaternion(q, Kind::Angle, index);
    UnitInput input;
    if (norm_squared(q) == Number(1)) {
        const Forms forms = guessed_forms(values_of(q));
        input.name = names::q(index);
        input.operand = DotOperand{quaternion_literal(q, forms), values_of(q), forms};
        return input;
    }
    input.name = ex::sym("q", Decoration::Hat, index);
    Normalization n = normalization(q, names::q(index), input.name);
    input.operand = DotOperand{quaternion_literal(n.value, n.forms), values_of(n.value), n.forms};
    input.steps.push_back(step("angle.normalize_input", {}, std::move(n.steps)));
    return input;
}

} // namespace

Solution solve_angle(const Quaternion& q1, const Quaternion& q2) {
    UnitInput first = unit_input(q1, "1");
    UnitInput second = unit_input(q2, "2");
    Solution s;
    s.given = ex::list({given_quaternion(names::q("1"), q1), given_quaternion(names::q("2"), q2)});
    for (auto& st : first.steps) s.steps.push_back(std::move(st));
    for (auto& st : second.steps) s.steps.push_back(std::move(st));

    const Expr dot_name = names::dot(first.name, second.name);
    const DotWork work = dot_chain(dot_name, first.operand, second.operand, true);
    s.steps.push_back(step("angle.dot", work.math));

    const Angle theta = acos_of(work.value);
    const Expr theta_value = ex::degrees(ex::num(theta.degrees));
    s.steps.push_back(step("angle.acos", chain({names::theta(), ex::apply(Function::Acos, dot_name),
                                               ex::apply(Function::Acos, ex::num(work.value, work.form)), theta_value})));

    // DESIGN.md: q and −q are the same rotation, so the turn between the two
    // orientations is 2·acos(|q₁ • q₂|), never more than 180°.
    s.notes.push_back(step("angle.note.same_rotation"));
    const Number magnitude = work.value.abs();
    const Angle turn = Angle::from_degrees(Number(2) * acos_of(magnitude).degrees);
    s.notes.push_back(step("angle.note.rotation_between",
                           chain({ex::product({ex::num(2), ex::apply(Function::Acos, ex::abs(dot_name))}),
                                  ex::product({ex::num(2), ex::apply(Function::Acos, ex::num(magnitude, work.form))}),
                                  ex::degrees(ex::num(turn.degrees))})));

    s.answer = make_answer(AnswerShape::Angle, {theta.degrees}, {}, chain({names::theta(), theta_value}));
    return s;
}

} // namespace qtutor::solvers
