#include "qtutor/render/key/answer_key_json.hpp"

#include <algorithm>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/render/key/policy_text.hpp"
#include "qtutor/render/print/answer_display.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/render/solution/json_renderer.hpp"
#include "qtutor/render/solution/prompt_renderer.hpp"
#include "qtutor/version.hpp"

namespace qtutor {

namespace {

using nlohmann::json;

// The sections of a plan file as the sheet drew them (the points are the items').
json plan_json(const std::vector<SectionPlan>& plan) {
    json sections = json::array();
    for (const SectionPlan& section : plan) {
        json entry{{"section", section.selector},
                   {"count", section.count},
                   {"difficulty", std::string(difficulty_name(section.difficulty))}};
        if (!section.angles.empty()) entry["angles"] = section.angles;
        if (!section.axes.empty()) entry["axes"] = section.axes;
        sections.push_back(std::move(entry));
    }
    return sections;
}

// Every value the key writes replaces bytes that are not UTF-8 (a roster in
// Latin-1) instead of failing halfway through the file.
std::string dump(const json& value, int indent = -1) {
    return value.dump(indent, ' ', false, json::error_handler_t::replace);
}

// The usage names of the operands the problem has: "Q1 Q2"; for rotate the form it uses.
std::vector<std::string_view> operand_names(const Problem& problem) {
    const auto forms = operand_forms(kind_info(problem.kind));
    if (forms.size() > 1 && problem.quaternions.empty()) return forms.back();
    return forms.front();
}

json check(const Solution& solution, const CheckPolicy& rules) {
    const CheckPolicy policy = answer_key_policy(solution, rules);
    const AnswerShape shape = solution.answer.shape;
    json tolerance{{"significant_figures", policy.significant_figures}};
    if (shape == AnswerShape::Angle || shape == AnswerShape::AxisAngle) tolerance["degrees"] = policy.angle_degrees;
    if (policy.absolute_tolerance > 0) tolerance["absolute"] = policy.absolute_tolerance;
    tolerance["rule"] = tolerance_rule(shape, policy);
    return {{"shape", answer_shape_name(solution.answer.shape)},
            {"components", answer_value_count(solution.answer.shape)},
            {"tolerance", std::move(tolerance)},
            {"accept_negated", policy.accept_negated}};
}

json student_json(const SheetVariant& variant) {
    if (!variant.student) return nullptr;
    return {{"id", variant.student->id}, {"name", variant.student->name}};
}

} // namespace

CheckPolicy answer_key_policy(const Solution& solution, const CheckPolicy& rules) {
    CheckPolicy policy = rules;
    policy.accept_negated = default_check_policy(solution.problem.kind).accept_negated;
    return policy;
}

std::vector<std::string> solve_operands(const Problem& problem) {
    // Enough places that an approximate operand reads back to the same value within
    // Number's tolerance; exact ones print exactly.
    PrintOptions options;
    options.decimals = 15;
    options.rationalize = false;
    std::vector<std::string> out;
    for (const std::string_view name : operand_names(problem)) {
        const std::string_view placeholder = placeholder_of_operand(name);
        if (placeholder == "angle" || placeholder == "angle1" || placeholder == "angle2") {
            const auto& angle = placeholder == "angle2" ? problem.angle2 : problem.angle;
            if (!angle) throw std::logic_error("the problem has no angle");
            // A bare number is read as degrees.
            out.push_back(print(ex::num(angle->degrees), Syntax::Ascii, options));
        } else {
            out.push_back(print(prompt_operand(problem, placeholder), Syntax::Ascii, options));
        }
    }
    return out;
}

json answer_key_item(const SolvedExercise& item, int number, const PrintOptions& options, const CheckPolicy& rules) {
    const Exercise& exercise = item.exercise;
    // Its members are moved into the item, not copied: the steps are most of a key.
    json solution = solution_json(item.solution, options);
    json operand_list = json::array();
    for (const auto name : operand_names(exercise.problem)) operand_list.push_back(std::string(name));

    json out;
    out["id"] = exercise.id;
    out["number"] = number;
    out["section"] = item_section(exercise);
    out["kind"] = std::string(kind_info(exercise.problem.kind).name);
    out["points"] = item.points;
    out["title"] = std::move(solution.at("title"));
    out["parameters"] = {{"operand_names", std::move(operand_list)},
                         {"operands", solve_operands(exercise.problem)},
                         {"prompt_index", exercise.prompt}};
    // Only a word problem has one: the keys of the other items stay as they were.
    if (!exercise.story.empty()) out["parameters"]["story"] = exercise.story;
    out["prompt"] = {{"text", render_prompt(exercise, PromptSyntax::Unicode, options)},
                     {"markdown", render_prompt(exercise, PromptSyntax::Markdown, options)},
                     {"latex", render_prompt(exercise, PromptSyntax::Latex, options)}};
    out["given"] = std::move(solution.at("given"));
    out["answer"] = std::move(solution.at("answer"));
    out["steps"] = std::move(solution.at("steps"));
    out["notes"] = std::move(solution.at("notes"));
    out["check"] = check(item.solution, rules);
    return out;
}

AnswerKeyWriter::AnswerKeyWriter(std::ostream& out, const SheetInfo& info, const PrintOptions& options)
    : m_out(out), m_options(options), m_rules(info.header.rules) {
    // Written field by field, in this order, so that the variants can follow one by one.
    std::vector<std::pair<std::string, json>> fields{
        {"schema", "qtutor-answer-key"},
        {"version", answer_key_version},
        {"generator", std::string(program_version)},
        {"title", info.header.title},
        {"school", info.header.school},
        {"course", info.header.course},
        {"date", info.header.date},
        // 64-bit seeds do not fit a JSON reader's doubles.
        {"seed", std::to_string(info.seed)},
        {"difficulty", info.difficulty},
        {"sections", info.sections},
        {"count_per_section", info.count_per_section},
    };
    if (!info.plan.empty()) fields.emplace_back("plan", plan_json(info.plan));
    m_out << "{\n";
    for (const auto& [key, value] : fields) m_out << "  " << dump(key) << ": " << dump(value) << ",\n";
    m_out << "  \"variants\": [";
}

void AnswerKeyWriter::add(const SheetVariant& variant) {
    if (m_finished) throw std::logic_error("AnswerKeyWriter::add after finish");
    // One item per line, compact: a sheet of 10,000 students stays a quarter
    // smaller than indented JSON, and grep finds an item by its id. The variant
    // is written whole or, when an item throws, not at all.
    std::string text = (m_first ? "\n" : ",\n");
    text += "    {\"student\": " + dump(student_json(variant)) + ", \"seed\": " + dump(std::to_string(variant.seed)) +
            ", \"items\": [";
    int number = 0;
    for (const auto& item : variant.items) {
        text += (number == 0 ? "\n      " : ",\n      ") + dump(answer_key_item(item, number + 1, m_options, m_rules));
        ++number;
    }
    text += number == 0 ? "]}" : "\n    ]}";
    m_out << text;
    m_first = false;
}

void AnswerKeyWriter::finish() {
    if (m_finished) return;
    m_finished = true;
    m_out << (m_first ? "]\n}\n" : "\n  ]\n}\n");
    m_out.flush();
}

} // namespace qtutor
