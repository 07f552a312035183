#include "qtutor/render/solution/json_renderer.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "qtutor/core/model/kind.hpp"
#include "qtutor/render/print/answer_display.hpp"

namespace qtutor {

namespace {

using nlohmann::json;

class JsonRenderer {
public:
    // JSON readers typeset the LaTeX themselves: no \allowbreak hints in it.
    JsonRenderer(const PrintOptions& options, const PhraseSource& phrases) : m_options(options), m_phrases(phrases) {
        m_options.latex_breaks = false;
    }

    json render(const Solution& solution) const {
        const KindInfo& info = kind_info(solution.problem.kind);
        json out;
        out["kind"] = std::string(info.name);
        out["section"] = std::string(info.section);
        out["title"] = solution_title(solution, m_phrases);
        out["given"] = math(solution.given);
        out["steps"] = steps(solution.steps);
        out["answer"] = answer(solution.answer);
        out["notes"] = steps(solution.notes);
        return out;
    }

private:
    // {text, latex, ascii} of an expression; null for none.
    json math(const Expr& e) const {
        if (!e) return {{"text", nullptr}, {"latex", nullptr}, {"ascii", nullptr}};
        return {{"text", print(e, Syntax::Unicode, m_options)},
                {"latex", print(e, Syntax::Latex, m_options)},
                {"ascii", print(e, Syntax::Ascii, m_options)}};
    }

    json steps(const std::vector<Step>& list) const {
        json out = json::array();
        for (const auto& s : list) {
            json item = math(s.math);
            item["phrase_key"] = s.phrase;
            item["phrase"] = step_phrase(m_phrases, s.phrase);
            item["steps"] = steps(s.substeps);
            out.push_back(std::move(item));
        }
        return out;
    }

    // The ASCII textbook string of a value, or its decimals when approximate.
    std::string exact_string(const Number& n, bool angle) const {
        PrintOptions options = m_options;
        if (angle) options.decimals = m_options.degree_decimals;
        return print_number(n, NumberForm::Textbook, Syntax::Ascii, options);
    }

    // The values laid out by shape, each leaf made by `leaf`.
    template <typename Leaf>
    static json shaped(AnswerShape shape, const std::vector<Number>& values, Leaf leaf) {
        switch (shape) {
        case AnswerShape::Scalar:
        case AnswerShape::Angle: return leaf(values[0]);
        case AnswerShape::Quaternion:
        case AnswerShape::Vector: {
            json out = json::array();
            for (const auto& v : values) out.push_back(leaf(v));
            return out;
        }
        case AnswerShape::Matrix: {
            json out = json::array();
            for (std::size_t r = 0; r < 3; ++r) {
                json row = json::array();
                for (std::size_t c = 0; c < 3; ++c) row.push_back(leaf(values[3 * r + c]));
                out.push_back(std::move(row));
            }
            return out;
        }
        case AnswerShape::Parts: return {{"real", leaf(values[0])}, {"vector", {leaf(values[1]), leaf(values[2]), leaf(values[3])}}};
        case AnswerShape::AxisAngle: return {{"axis", {leaf(values[0]), leaf(values[1]), leaf(values[2])}}, {"angle", leaf(values[3])}};
        }
        throw std::logic_error("unknown answer shape");
    }

    json answer(const Answer& a) const {
        if (a.values.size() != answer_value_count(a.shape)) {
            throw std::logic_error("answer: " + std::to_string(a.values.size()) + " values do not fit the shape " +
                                   answer_shape_name(a.shape));
        }
        const bool angle = a.shape == AnswerShape::Angle;
        json out = math(answer_expression(a, m_options));
        out["shape"] = answer_shape_name(a.shape);
        out["value"] = shaped(a.shape, a.values, [](const Number& n) { return json(n.to_double()); });
        out["exact"] = shaped(a.shape, a.values, [&](const Number& n) { return json(exact_string(n, angle)); });
        out["approximate"] = std::any_of(a.values.begin(), a.values.end(), [](const Number& n) { return !n.is_exact(); });
        return out;
    }

    PrintOptions m_options;
    const PhraseSource& m_phrases;
};

} // namespace

nlohmann::json solution_json(const Solution& solution, const PrintOptions& options, const PhraseSource& phrases) {
    return JsonRenderer(options, phrases).render(solution);
}

} // namespace qtutor
