#include "qtutor/render/key/key_fields.hpp"

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/core/check/answer_checker.hpp"

namespace qtutor::detail {

namespace {

constexpr std::int64_t max_points = 1000;
constexpr std::int64_t max_number = 1'000'000;
constexpr double max_absolute_tolerance = 1.0;

// check.tolerance.NAME when the key has it: a number above 0 and at most `max`.
std::optional<double> optional_tolerance(const ItemFields& f, const json& tolerance, const std::string& name, double max) {
    const auto it = tolerance.find(name);
    if (it == tolerance.end()) return std::nullopt;
    const std::string where = "check.tolerance." + name;
    if (!it->is_number()) f.fail(where, fmt::format("expected a number, found {}", type_name(*it)));
    const double value = it->get<double>();
    if (!(value > 0 && value <= max)) {
        f.fail(where, fmt::format("{} is out of range (above 0, at most {})", it->dump(), max));
    }
    return value;
}

} // namespace

std::string shape_list() { return "scalar, angle, quaternion, vector, matrix, parts, axis-angle"; }

std::optional<AnswerShape> shape_from_name(std::string_view name) {
    for (const AnswerShape shape : {AnswerShape::Scalar, AnswerShape::Angle, AnswerShape::Quaternion,
                                    AnswerShape::Vector, AnswerShape::Matrix, AnswerShape::Parts,
                                    AnswerShape::AxisAngle}) {
        if (name == answer_shape_name(shape)) return shape;
    }
    return std::nullopt;
}

const char* type_name(const json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "a boolean";
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "an array";
    return "an object";
}

KeyItem read_item_fields(const ItemFields& f, json& item, json& stored_answer) {
    KeyItem k;
    k.id = f.string("id", max_id_length);
    k.number = static_cast<int>(f.integer("number", 1, max_number));
    const std::string kind_name = f.string("kind", 32);
    const auto kind = kind_from_name(kind_name);
    if (!kind) f.fail("kind", fmt::format("unknown kind '{}'", kind_name));
    k.kind = *kind;
    k.points = static_cast<int>(f.integer("points", 0, max_points));
    const json& operands = f.field("parameters.operands");
    if (!operands.is_array() || operands.empty() || operands.size() > 4) {
        f.fail("parameters.operands", "expected an array of 1 to 4 operands");
    }
    for (std::size_t i = 0; i < operands.size(); ++i) {
        k.operands.push_back(f.string(fmt::format("parameters.operands.{}", i), max_operand_length));
    }
    if (const json& parameters = f.field("parameters"); parameters.is_object() && parameters.contains("story")) {
        k.story = f.string("parameters.story", max_id_length);
        const KindSpec* story = find_story(k.story);
        if (story == nullptr) f.fail("parameters.story", fmt::format("unknown word problem '{}'", k.story));
        if (story->kind != k.kind) {
            f.fail("parameters.story", fmt::format("the word problem '{}' is a {} exercise, not {}", k.story,
                                                   kind_info(story->kind).name, kind_name));
        }
    }

    const AnswerShape shape = f.shape("check.shape");
    if (f.shape("answer.shape") != shape) f.fail("check.shape", "differs from answer.shape");
    const auto components = f.integer("check.components", 1, 9);
    if (static_cast<std::size_t>(components) != answer_value_count(shape)) {
        f.fail("check.components", fmt::format("{} does not fit the shape {} ({})", components, answer_shape_name(shape),
                                               answer_value_count(shape)));
    }
    k.policy.significant_figures = static_cast<int>(f.integer("check.tolerance.significant_figures", 1, max_significant_figures));
    const json& tolerance = f.field("check.tolerance");
    if (const auto a = optional_tolerance(f, tolerance, "absolute", max_absolute_tolerance)) k.policy.absolute_tolerance = *a;
    // A key written before angles had their own tolerance has none: the default then.
    if (const auto d = optional_tolerance(f, tolerance, "degrees", max_angle_tolerance_degrees)) k.policy.angle_degrees = *d;
    // The checker takes it from the kind, as it re-derives the answer from the operands:
    // a key that says otherwise was edited by hand.
    k.policy.accept_negated = f.boolean("check.accept_negated");
    if (k.policy.accept_negated != default_check_policy(k.kind).accept_negated) {
        f.fail("check.accept_negated", fmt::format("{} differs from the kind {}, which {} a negated answer: the key was "
                                                   "edited or comes from another version of qtutor",
                                                   k.policy.accept_negated, kind_name,
                                                   k.policy.accept_negated ? "does not accept" : "accepts"));
    }

    // Checked now for form; compared with a fresh solve when the variant is in scope.
    for (const auto& [path, leaf] : f.leaves("answer.value", shape)) {
        if (!leaf->is_number()) f.fail(path, fmt::format("expected a number, found {}", type_name(*leaf)));
    }
    for (const auto& [path, leaf] : f.leaves("answer.exact", shape)) {
        if (!leaf->is_string() || leaf->get_ref<const std::string&>().size() > max_operand_length) {
            f.fail(path, "expected a string of at most " + std::to_string(max_operand_length) + " bytes");
        }
    }
    json& answer = item["answer"];
    stored_answer = json::object({{"shape", std::move(answer["shape"])},
                                  {"value", std::move(answer["value"])},
                                  {"exact", std::move(answer["exact"])}});
    return k;
}

} // namespace qtutor::detail
