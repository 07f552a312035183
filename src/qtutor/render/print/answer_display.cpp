#include "qtutor/render/print/answer_display.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "qtutor/render/print/number_layout.hpp"

namespace qtutor {

const char* answer_shape_name(AnswerShape shape) {
    switch (shape) {
    case AnswerShape::Scalar: return "scalar";
    case AnswerShape::Angle: return "angle";
    case AnswerShape::Quaternion: return "quaternion";
    case AnswerShape::Vector: return "vector";
    case AnswerShape::Matrix: return "matrix";
    case AnswerShape::Parts: return "parts";
    case AnswerShape::AxisAngle: return "axis-angle";
    }
    throw std::logic_error("unknown answer shape");
}

Expr shaped_literal(AnswerShape shape, std::vector<Expr> leaves) {
    if (leaves.size() != answer_value_count(shape)) {
        throw std::logic_error("answer: " + std::to_string(leaves.size()) + " values do not fit the shape " +
                               answer_shape_name(shape));
    }
    switch (shape) {
    case AnswerShape::Scalar: return leaves[0];
    case AnswerShape::Angle: return ex::degrees(leaves[0]);
    case AnswerShape::Quaternion: return ex::quaternion(std::move(leaves));
    case AnswerShape::Vector: return ex::vector(std::move(leaves));
    case AnswerShape::Matrix: return ex::matrix(3, 3, std::move(leaves));
    case AnswerShape::Parts: return ex::list({leaves[0], ex::vector({leaves[1], leaves[2], leaves[3]})});
    case AnswerShape::AxisAngle: return ex::list({ex::vector({leaves[0], leaves[1], leaves[2]}), ex::degrees(leaves[3])});
    }
    throw std::logic_error("unknown answer shape");
}

namespace {

// An exact rational whose denominator has no prime but 2 and 5: it prints as a decimal.
bool is_terminating_decimal(const Number& n) {
    return n.is_exact() && n.exact().is_rational() && detail::terminating_decimal_places(n.exact().rational());
}

// "q⁻¹ ≈ [0.012346, …], to 6 decimal places": the label of the exact display, the
// values rounded, and the places said, since ≈ alone does not say how close.
Expr decimal_answer(const Answer& answer, const Expr& exact, const PrintOptions& options) {
    std::vector<Expr> leaves;
    for (const Number& value : answer.values) {
        leaves.push_back(ex::num(is_terminating_decimal(value) ? value : Number::approximate(value.to_double())));
    }
    Expr rounded = shaped_literal(answer.shape, std::move(leaves));
    const auto labelled = [](const Expr& e) {
        return e && e->kind == ExprKind::Chain && e->children.size() >= 2 && e->children.front()->kind != ExprKind::Number;
    };
    if (labelled(exact)) {
        rounded = ex::chain({exact->children.front(), rounded}, {Relation::Approx});
    } else if (answer.shape == AnswerShape::AxisAngle && exact && exact->kind == ExprKind::List &&
               exact->children.size() == 2 && labelled(exact->children[0]) && labelled(exact->children[1])) {
        // v̂ ≈ (…), θ ≈ …°: each part with its own label.
        rounded = ex::list({ex::chain({exact->children[0]->children.front(), rounded->children[0]}, {Relation::Approx}),
                            ex::chain({exact->children[1]->children.front(), rounded->children[1]}, {Relation::Approx})});
    }
    const int places = answer.shape == AnswerShape::Angle ? options.degree_decimals : options.decimals;
    return ex::list({rounded, ex::text("to " + std::to_string(places) + " decimal places")});
}

} // namespace

Expr answer_expression(const Answer& answer, const PrintOptions& options) {
    if (options.decimal_numbers &&
        !std::all_of(answer.values.begin(), answer.values.end(), [](const Number& n) { return is_terminating_decimal(n); })) {
        return decimal_answer(answer, answer_expression(answer), options);
    }
    if (answer.display) return answer.display;
    std::vector<Expr> leaves;
    for (std::size_t i = 0; i < answer.values.size(); ++i) {
        leaves.push_back(ex::num(answer.values[i], i < answer.forms.size() ? answer.forms[i] : NumberForm::Textbook));
    }
    return shaped_literal(answer.shape, std::move(leaves));
}

} // namespace qtutor
