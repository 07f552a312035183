#include "qtutor/core/solve/answer.hpp"

#include <stdexcept>
#include <string>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/solve/names.hpp"

namespace qtutor::solvers {

Answer make_answer(AnswerShape shape, std::vector<Number> values, Forms forms, Expr display) {
    forms.resize(values.size(), NumberForm::Textbook);
    Answer answer;
    answer.shape = shape;
    answer.values = std::move(values);
    answer.forms = std::move(forms);
    answer.display = std::move(display);
    return answer;
}

std::vector<Number> values_of(const Quaternion& q) {
    const auto c = q.components();
    return {c.begin(), c.end()};
}

std::vector<Number> values_of(const Vec3& v) {
    const auto c = v.components();
    return {c.begin(), c.end()};
}

std::vector<Number> values_of(const Matrix3& m) {
    std::vector<Number> values;
    for (const auto& row : m.rows) values.insert(values.end(), row.begin(), row.end());
    return values;
}

Expr named(const Expr& name, const Expr& value) { return chain({name, value}); }

Expr given_quaternion(const Expr& name, const Quaternion& q) {
    return named(name, quaternion_literal(q, guessed_forms(values_of(q))));
}

Expr degrees_of(const Angle& angle) { return ex::degrees(ex::num(angle.degrees)); }

Expr given_angle(const Angle& angle) { return named(names::theta(), degrees_of(angle)); }

void refuse_zero_quaternion(const Quaternion& q, Kind kind, std::string_view operand) {
    if (!q.is_zero()) return;
    const std::string_view message = kind_info(kind).zero_quaternion;
    if (message.empty()) throw std::logic_error("refuse_zero_quaternion: the kind takes the zero quaternion");
    throw MathError(std::string(message) + std::string(operand));
}

Step step(std::string phrase, Expr math, std::vector<Step> substeps) {
    return Step{std::move(phrase), std::move(math), std::move(substeps)};
}

} // namespace qtutor::solvers
