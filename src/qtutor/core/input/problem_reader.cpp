#include "qtutor/core/input/problem_reader.hpp"

#include <cctype>
#include <optional>
#include <string_view>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/input/input_lexer.hpp"
#include "qtutor/core/input/input_parser.hpp"

namespace qtutor {

namespace {

std::string count_phrase(std::size_t count) { return std::to_string(count) + (count == 1 ? " operand" : " operands"); }

// "rotate takes 2 operands (Q VECTOR) or 3 operands (AXIS ANGLE VECTOR), got 1"
std::string count_message(const KindInfo& info, const std::vector<std::vector<std::string_view>>& forms,
                          std::size_t got) {
    std::string message = std::string(info.name) + " takes ";
    for (std::size_t f = 0; f < forms.size(); ++f) {
        if (f > 0) message += " or ";
        message += count_phrase(forms[f].size()) + " (";
        for (std::size_t i = 0; i < forms[f].size(); ++i) {
            if (i > 0) message += ' ';
            message += forms[f][i];
        }
        message += ')';
    }
    return message + ", got " + std::to_string(got);
}

// x-axis, y-axis, z-axis and i, j, k as a vector operand: (1, 0, 0), (0, 1, 0), (0, 0, 1).
std::optional<Vec3> axis_word(std::string_view text) {
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
    const auto is = [&](std::string_view axis, std::string_view unit) {
        if (text == unit) return true;
        if (text.size() != axis.size()) return false;
        for (std::size_t i = 0; i < text.size(); ++i) {
            if (std::tolower(static_cast<unsigned char>(text[i])) != axis[i]) return false;
        }
        return true;
    };
    if (is("x-axis", "i")) return Vec3{1, 0, 0};
    if (is("y-axis", "j")) return Vec3{0, 1, 0};
    if (is("z-axis", "k")) return Vec3{0, 0, 1};
    return std::nullopt;
}

void read_operand(Problem& problem, const OperandName& operand, const std::string& text) {
    switch (operand.type) {
    case Operand::Quaternion:
        problem.quaternions.push_back(parse_quaternion(text));
        return;
    case Operand::Scalar:
        problem.scalars.push_back(parse_number(text));
        return;
    case Operand::Angle:
        (operand.field == OperandField::Angle2 ? problem.angle2 : problem.angle) = parse_angle(text);
        return;
    case Operand::Vector: {
        const std::optional<Vec3> axis = axis_word(text);
        std::optional<Vec3>& field = operand.field == OperandField::Axis    ? problem.axis
                                     : operand.field == OperandField::Axis2 ? problem.axis2
                                                                            : problem.vector;
        field = axis ? *axis : parse_vector(text);
        return;
    }
    case Operand::Units:
        problem.units = parse_units(text);
        return;
    case Operand::Matrix:
        problem.matrix = parse_matrix(text);
        return;
    }
}

} // namespace

Problem read_problem(Kind kind, const std::vector<std::string>& typed) {
    const KindInfo& info = kind_info(kind);
    const auto forms = operand_forms(info);
    // A product of units may be typed unquoted, one unit a word: `units i j k` is `units "i j k"`.
    std::vector<std::string> operands = typed;
    if (forms.size() == 1 && forms[0].size() == 1 && operand_named(forms[0][0]).type == Operand::Units &&
        operands.size() > 1) {
        std::string joined;
        for (const std::string& word : typed) joined += (joined.empty() ? "" : " ") + word;
        operands = {joined};
    }
    const std::vector<std::string_view>* form = nullptr;
    for (const auto& f : forms) {
        if (f.size() == operands.size()) form = &f;
    }
    if (form == nullptr) throw Error(count_message(info, forms, operands.size()));

    Problem problem;
    problem.kind = kind;
    for (std::size_t i = 0; i < operands.size(); ++i) {
        const OperandName& operand = operand_named((*form)[i]);
        try {
            read_operand(problem, operand, operands[i]);
            // A product of units has no numbers (and the lexer does not read i⃗'s arrow).
            if (operand.type != Operand::Units && has_decimal_literal(operands[i])) problem.written_in_decimals = true;
        } catch (const InputError& e) {
            throw InputError("operand " + std::to_string(i + 1) + " (" + std::string(operand.name) + "): " + e.what(),
                             e.input(), e.position());
        }
    }
    return problem;
}

} // namespace qtutor
