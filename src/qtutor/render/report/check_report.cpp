#include "qtutor/render/report/check_report.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "qtutor/render/print/answer_display.hpp"
#include "qtutor/render/print/number_layout.hpp"
#include "qtutor/render/solution/json_renderer.hpp"
#include "qtutor/catalog/mistake_catalog.hpp"
#include "qtutor/render/solution/text_renderer.hpp"
#include "qtutor/render/text/text_width.hpp"

namespace qtutor {

namespace {

using nlohmann::json;

constexpr std::size_t page_width = 80;

// One value as the student wrote it: a decimal literal keeps its digits (0.50
// stays 0.50, not 1/2); anything else is the number read.
Expr leaf(const AnswerValue& written, bool radians) {
    const Number& value = written.value;
    if (written.digits && written.digits->decimal && !radians) {
        // A decimal literal is an exact rational with a power of ten below: its digits, not a double's.
        const std::string digits = value.is_exact() && value.exact().is_rational()
                                       ? detail::fixed_decimal(value.exact().rational().abs(), written.digits->decimal_places)
                                       : fmt::format("{:.{}f}", std::fabs(value.to_double()), std::max(written.digits->decimal_places, 0));
        const Expr text = ex::text(digits);
        return value.sign() < 0 ? ex::neg(text) : text;
    }
    return ex::num(value);
}

Expr laid_out(const StudentAnswer& read) {
    std::vector<Expr> leaves;
    for (const AnswerValue& written : read.values) leaves.push_back(leaf(written, read.radians));
    return shaped_literal(read.shape, std::move(leaves));
}

// The label of a displayed answer "q₁q₂ = …": the first item of its chain.
Expr label_of(const Expr& display) {
    if (display && display->kind == ExprKind::Chain && display->children.size() >= 2 &&
        display->children.front()->kind != ExprKind::Number) {
        return display->children.front();
    }
    return {};
}

json value_json(const StudentAnswer& read) {
    std::vector<double> v;
    for (const Number& n : read.numbers()) v.push_back(n.to_double());
    switch (read.shape) {
    case AnswerShape::Scalar:
    case AnswerShape::Angle: return v.at(0);
    case AnswerShape::Quaternion:
    case AnswerShape::Vector: return v;
    case AnswerShape::Matrix: return json::array({{v.at(0), v.at(1), v.at(2)}, {v.at(3), v.at(4), v.at(5)}, {v.at(6), v.at(7), v.at(8)}});
    case AnswerShape::Parts: return {{"real", v.at(0)}, {"vector", {v.at(1), v.at(2), v.at(3)}}};
    case AnswerShape::AxisAngle: return {{"axis", {v.at(0), v.at(1), v.at(2)}}, {"angle", v.at(3)}};
    }
    throw std::logic_error("check_result_json: unknown shape");
}

json text_json(std::string_view key) {
    const MistakeText t = mistake_text(key);
    return {{"key", key}, {"name", t.name}, {"feedback", t.feedback}};
}

std::string components_line(const CheckResult& result) {
    std::string line;
    for (const auto& c : result.components) {
        line += (line.empty() ? "" : ", ") + c.name + (c.correct ? " \u2713" : " \u2717");
        if (c.correct && !c.credited) line += " (no credit)";
    }
    return line;
}

} // namespace

std::string_view verdict_name(Verdict verdict) {
    switch (verdict) {
    case Verdict::Correct: return "correct";
    case Verdict::PartiallyCorrect: return "partially correct";
    case Verdict::Incorrect: return "incorrect";
    case Verdict::Invalid: return "invalid";
    }
    throw std::logic_error("unknown verdict");
}

std::string_view verdict_key(Verdict verdict) {
    return verdict == Verdict::PartiallyCorrect ? "partially_correct" : verdict_name(verdict);
}

std::string score_decimal(double score) {
    std::string s = fmt::format("{:.2f}", score);
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}

std::string score_fraction(const CheckResult& result) {
    // Parts weigh the real part 3/6 and each vector component 1/6 (axis-angle: the angle
    // 3/6, each axis component 1/6); others alike.
    const bool parts = result.read &&
                       (result.read->shape == AnswerShape::Parts || result.read->shape == AnswerShape::AxisAngle) &&
                       result.components.size() == 4;
    const std::size_t whole = parts ? 6 : std::max<std::size_t>(result.components.size(), 1);
    const auto got = static_cast<long long>(std::llround(result.score * static_cast<double>(whole)));
    return fmt::format("{}/{}", got, whole);
}

Expr read_expression(const StudentAnswer& read, const Answer& expected) {
    const Expr value = laid_out(read);
    if (read.shape != expected.shape) return value;
    const Expr& display = expected.display;
    const bool two_parts = read.shape == AnswerShape::Parts || read.shape == AnswerShape::AxisAngle;
    if (two_parts && display && display->kind == ExprKind::List && display->children.size() == 2) {
        const Expr real_label = label_of(display->children[0]);
        const Expr vector_label = label_of(display->children[1]);
        if (real_label && vector_label) {
            return ex::list({ex::equals({real_label, value->children[0]}), ex::equals({vector_label, value->children[1]})});
        }
        return value;
    }
    if (const Expr label = label_of(display)) return ex::equals({label, value});
    return value;
}

json read_json(const StudentAnswer& read, const Answer& expected, const PrintOptions& options) {
    const Expr shown = read_expression(read, expected);
    return {{"shape", answer_shape_name(read.shape)},
            {"text", print(shown, Syntax::Unicode, options)},
            {"ascii", print(shown, Syntax::Ascii, options)},
            {"value", value_json(read)}};
}

std::string render_check_text(const CheckResult& result, const Solution& solution, bool show_steps,
                              const PrintOptions& options) {
    std::string out;
    if (result.verdict == Verdict::Invalid) {
        out += fmt::format("Verdict: invalid\nCannot be read: {} (at byte {})\n", result.message, result.position);
    } else {
        if (result.read) out += "Read as: " + print(read_expression(*result.read, solution.answer), Syntax::Unicode, options) + "\n";
        out += fmt::format("Verdict: {}\n", verdict_name(result.verdict));
        out += fmt::format("Score: {} ({})\n", score_fraction(result), score_decimal(result.score));
        if (!result.components.empty()) out += "Components: " + components_line(result) + "\n";
        if (result.mistake) {
            const MistakeText t = mistake_text(*result.mistake);
            out += fmt::format("Mistake: {}\n", t.name);
            out += wrap_words(t.feedback, "  ", 2, page_width);
        }
        for (const auto& note : result.notes) {
            const MistakeText t = mistake_text(note);
            out += fmt::format("Note: {}\n", t.name);
            out += wrap_words(t.feedback, "  ", 2, page_width);
        }
    }
    if (show_steps) out += "\n" + render_text(solution, options);
    return out;
}

json check_result_json(const CheckResult& result, const Solution& solution, bool show_steps, const PrintOptions& options) {
    json out;
    out["verdict"] = verdict_key(result.verdict);
    out["score"] = result.score;
    json components = json::array();
    for (const auto& c : result.components) components.push_back({{"name", c.name}, {"correct", c.correct}, {"credited", c.credited}});
    out["components"] = std::move(components);
    out["mistake"] = result.mistake ? text_json(*result.mistake) : json(nullptr);
    json notes = json::array();
    for (const auto& note : result.notes) notes.push_back(text_json(note));
    out["notes"] = std::move(notes);
    out["read"] = result.read ? read_json(*result.read, solution.answer, options) : json(nullptr);
    if (result.verdict == Verdict::Invalid) {
        out["message"] = result.message;
        out["position"] = result.position;
    }
    if (show_steps) out["solution"] = solution_json(solution, options);
    return out;
}

std::string feedback_line(const CheckResult& result) {
    if (result.verdict == Verdict::Invalid) return "Cannot be read: " + result.message;
    std::vector<std::string> parts;
    if (result.mistake) {
        const MistakeText t = mistake_text(*result.mistake);
        parts.push_back(fmt::format("{}: {}", t.name, t.feedback));
    }
    if (result.verdict != Verdict::Correct && !result.mistake) {
        std::string wrong;
        for (const auto& c : result.components) {
            if (!c.correct) wrong += (wrong.empty() ? "" : ", ") + c.name;
        }
        if (!wrong.empty()) parts.push_back("Wrong: " + wrong + ".");
    }
    for (const auto& note : result.notes) parts.push_back(std::string(mistake_text(note).feedback));
    std::string line;
    for (const auto& p : parts) line += (line.empty() ? "" : " ") + p;
    return line;
}

} // namespace qtutor
