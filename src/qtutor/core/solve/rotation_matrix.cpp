#include "qtutor/core/solve/rotation_matrix.hpp"


#include "qtutor/core/math/matrix3.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/names.hpp"
#include "qtutor/core/solve/norm.hpp"
#include "qtutor/core/solve/rotation_quaternion.hpp"
#include "qtutor/core/math/trig.hpp"

namespace qtutor::solvers {

namespace {

// Section 10's matrix with w, x, y, z written as the given expressions (the
// symbols for the formula, parenthesized numbers for the substitution).
Expr section10_matrix(const Expr& w, const Expr& x, const Expr& y, const Expr& z) {
    const auto two_sq = [](const Expr& a) { return ex::product({ex::num(2), ex::power(a, ex::num(2))}); };
    const auto two_prod = [](const Expr& a, const Expr& b) { return ex::product({ex::num(2), a, b}); };
    const auto one_minus = [&](const Expr& a, const Expr& b) {
        return ex::sum({ex::num(1), ex::neg(two_sq(a)), ex::neg(two_sq(b))});
    };
    const auto plus = [&](const Expr& a, const Expr& b, const Expr& c, const Expr& d) {
        return ex::sum({two_prod(a, b), two_prod(c, d)});
    };
    const auto minus = [&](const Expr& a, const Expr& b, const Expr& c, const Expr& d) {
        return ex::sum({two_prod(a, b), ex::neg(two_prod(c, d))});
    };
    return ex::matrix(3, 3,
                      {one_minus(y, z), minus(x, y, w, z), plus(x, z, w, y),
                       plus(x, y, w, z), one_minus(x, z), minus(y, z, w, x),
                       minus(x, z, w, y), plus(y, z, w, x), one_minus(x, y)});
}

// Skew(v) with its entries written as the given expressions: [[0, −z, y], [z, 0, −x], [−y, x, 0]].
Expr skew_matrix(const Expr& x, const Expr& y, const Expr& z) {
    return ex::matrix(3, 3, {ex::num(0), ex::neg(z), y, z, ex::num(0), ex::neg(x), ex::neg(y), x, ex::num(0)});
}

// The forms of Skew(v̂)'s entries: each entry is ±a component of v̂.
Forms skew_forms(const Forms& axis_forms) {
    const auto f = [&](std::size_t i) { return i < axis_forms.size() ? axis_forms[i] : NumberForm::Textbook; };
    const NumberForm t = NumberForm::Textbook;
    return {t, f(2), f(1), f(2), t, f(0), f(1), f(0), t};
}

// 1 − c with the value of c: 1 − 1/2, 1 − 0, and 1 + 1/2 for a negative c.
Expr one_minus_value(const Number& c) {
    if (c.sign() < 0) return ex::sum({ex::num(1), ex::num(-c)});
    return ex::sum({ex::num(1), ex::neg(ex::num(c))});
}

} // namespace

Solution solve_matrix(const Quaternion& given) {
    refuse_zero_quaternion(given, Kind::Matrix);
    Solution s;
    s.given = ex::list({given_quaternion(names::q(), given)});
    Quaternion q = given;
    Forms forms = guessed_forms(values_of(given));
    if (!(norm_squared(given) == Number(1))) {
        Normalization n = normalization(given, names::q(), names::q("n"));
        s.steps.push_back(step("matrix.normalize_first", named(names::q("n"), quaternion_literal(n.value, n.forms)),
                               std::move(n.steps)));
        s.notes.push_back(step("matrix.note.normalized"));
        q = n.value;
        forms = n.forms;
    }
    const Matrix3 r = rotation_matrix(q);
    const Expr r_name = names::scalar("R");
    const auto& [w, x, y, z] = q;
    s.steps.push_back(step("matrix.formula",
                           ex::equals({r_name, section10_matrix(names::scalar("w"), names::scalar("x"),
                                                                names::scalar("y"), names::scalar("z"))})));
    s.steps.push_back(step("matrix.components",
                           ex::list({named(names::scalar("w"), ex::num(w, forms[0])),
                                     named(names::scalar("x"), ex::num(x, forms[1])),
                                     named(names::scalar("y"), ex::num(y, forms[2])),
                                     named(names::scalar("z"), ex::num(z, forms[3]))})));
    s.steps.push_back(step("matrix.substitute",
                           chain({r_name,
                                  section10_matrix(paren_num(w, forms[0]), paren_num(x, forms[1]),
                                                   paren_num(y, forms[2]), paren_num(z, forms[3])),
                                  matrix_literal(r)})));
    s.answer = make_answer(AnswerShape::Matrix, values_of(r), {}, named(r_name, matrix_literal(r)));
    return s;
}

Solution solve_rodrigues(const Vec3& axis, const Angle& angle) {
    const AxisWork axis_work = axis_normalization(axis);
    const Number sin_theta = sin_of(angle);
    const Number cos_theta = cos_of(angle);
    const Number one_minus_cos = Number(1) - cos_theta;
    const Matrix3 skew = Matrix3::skew(axis_work.unit);
    const Matrix3 skew2 = skew * skew;
    const Matrix3 identity = Matrix3::identity();
    const Matrix3 r = rodrigues_matrix(axis, angle);

    const Expr r_name = names::scalar("R");
    const Expr v_hat = names::hat("v");
    const Expr theta = names::theta();
    const Expr skew_name = ex::apply(Function::Skew, v_hat);
    const Expr skew2_name = ex::power(ex::apply(Function::Skew, v_hat), ex::num(2));
    const Expr one_minus_cos_name = ex::sum({ex::num(1), ex::neg(ex::apply(Function::Cos, theta))});
    const Forms s_forms = skew_forms(axis_work.forms);
    const Expr skew_literal = matrix_literal(skew, s_forms);
    const Expr skew2_literal = matrix_literal(skew2);

    Solution s;
    s.given = ex::list({given_angle(angle), named(names::arrow("v"), vector_literal(axis))});
    s.steps.push_back(step("rodrigues.formula",
                           ex::equals({r_name, ex::sum({names::scalar("I"),
                                                        ex::product({ex::apply(Function::Sin, theta), skew_name}, ProductStyle::Dot),
                                                        ex::product({ex::paren(one_minus_cos_name), skew2_name}, ProductStyle::Dot)})})));
    s.steps.push_back(axis_work.step);
    s.steps.push_back(step("rodrigues.skew",
                           chain({skew_name,
                                  skew_matrix(names::scalar("v", "x"), names::scalar("v", "y"), names::scalar("v", "z")),
                                  skew_literal})));
    s.steps.push_back(step("rodrigues.skew_squared",
                           chain({skew2_name, ex::product({skew_name, skew_name}),
                                  ex::product({skew_literal, skew_literal}), skew2_literal})));
    s.steps.push_back(step(
        "rodrigues.trig",
        ex::list({chain({ex::apply(Function::Sin, theta), ex::apply(Function::Sin, degrees_of(angle)), ex::num(sin_theta)}),
                  chain({one_minus_cos_name, ex::sum({ex::num(1), ex::neg(ex::apply(Function::Cos, degrees_of(angle)))}),
                         one_minus_value(cos_theta), ex::num(one_minus_cos)})})));
    s.steps.push_back(step(
        "rodrigues.substitute",
        chain({r_name,
               ex::sum({matrix_literal(identity), scaled(sin_theta, skew_literal), scaled(one_minus_cos, skew2_literal)}),
               ex::sum({matrix_literal(identity), matrix_literal(sin_theta * skew),
                        matrix_literal(one_minus_cos * skew2)}),
               matrix_literal(r)})));
    s.answer = make_answer(AnswerShape::Matrix, values_of(r), {}, named(r_name, matrix_literal(r)));
    return s;
}

} // namespace qtutor::solvers
