#include "qtutor/render/answer_display.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace qtutor {

std::size_t answer_value_count(AnswerShape shape) {
    switch (shape) {
    case AnswerShape::Scalar:
    case AnswerShape::Angle: return 1;
    case AnswerShape::Quaternion:
    case AnswerShape::Parts: return 4;
    case AnswerShape::Vector: return 3;
    case AnswerShape::Matrix: return 9;
    }
    throw std::logic_error("unknown answer shape");
}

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

Expr answer_expression(const Answer& answer) {
    if (answer.display) return answer.display;
    if (answer.values.size() != answer_value_count(answer.shape)) {
        throw std::logic_error("answer: " + std::to_string(answer.values.size()) + " values do not fit the shape " +
                               answer_shape_name(answer.shape));
    }
    std::vector<Expr> leaves;
    for (std::size_t i = 0; i < answer.values.size(); ++i) {
        leaves.push_back(ex::num(answer.values[i], i < answer.forms.size() ? answer.forms[i] : NumberForm::Textbook));
    }
    switch (answer.shape) {
    case AnswerShape::Scalar: return leaves[0];
    case AnswerShape::Angle: return ex::degrees(leaves[0]);
    case AnswerShape::Quaternion: return ex::quaternion(std::move(leaves));
    case AnswerShape::Vector: return ex::vector(std::move(leaves));
    case AnswerShape::Matrix: return ex::matrix(3, 3, std::move(leaves));
    case AnswerShape::Parts: return ex::list({leaves[0], ex::vector({leaves[1], leaves[2], leaves[3]})});
    }
    throw std::logic_error("unknown answer shape");
}

} // namespace qtutor
