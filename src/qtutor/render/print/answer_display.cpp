#include "qtutor/render/print/answer_display.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace qtutor {

const char* answer_shape_name(AnswerShape shape) {
    switch (shape) {
    case AnswerShape::Scalar: return "scalar";
    case AnswerShape::Angle: return "angle";
    case AnswerShape::Quaternion: return "quaternion";
    case AnswerShape::Vector: return "vector";
    case AnswerShape::Matrix: return "matrix";
    case AnswerShape::Parts: return "parts";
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
    }
    throw std::logic_error("unknown answer shape");
}

Expr answer_expression(const Answer& answer) {
    if (answer.display) return answer.display;
    std::vector<Expr> leaves;
    for (std::size_t i = 0; i < answer.values.size(); ++i) {
        leaves.push_back(ex::num(answer.values[i], i < answer.forms.size() ? answer.forms[i] : NumberForm::Textbook));
    }
    return shaped_literal(answer.shape, std::move(leaves));
}

} // namespace qtutor
