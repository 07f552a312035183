#include "qtutor/wasm/web_api.hpp"

#include <charconv>
#include <cstdint>
#include <optional>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/generate/solved_exercises.hpp"
#include "qtutor/core/input/answer_reader.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/render/key/answer_key_reader.hpp"
#include "qtutor/render/report/check_report.hpp"
#include "qtutor/render/solution/prompt_renderer.hpp"
#include "qtutor/render/solution/solution_renderer.hpp"

namespace qtutor::web {

namespace {

using nlohmann::json;

// How the key reader's messages name the item: "item: answer.value[1]: …".
constexpr std::string_view item_name = "item";
constexpr std::string_view item_path = "variants[0].items[0]";

const json& member(const json& request, const char* name) {
    const auto it = request.find(name);
    if (it == request.end()) throw Error(fmt::format("the request has no \"{}\"", name));
    return *it;
}

std::string text_member(const json& request, const char* name) {
    const json& v = member(request, name);
    if (!v.is_string()) throw Error(fmt::format("\"{}\" must be a string", name));
    return v.get<std::string>();
}

// The item read as `qtutor check` reads a key of one variant without a roster,
// so that it is held to every check the key reader makes, and solved with its steps.
struct ReadItem {
    AnswerKey key;
    CheckableItem checkable;
};

ReadItem read_item(const json& request) {
    const json& item = member(request, "item");
    if (!item.is_object()) throw Error("\"item\" must be an object: an item of a JSON answer key");
    const json document = {{"schema", "qtutor-answer-key"},
                           {"version", answer_key_version},
                           {"title", ""},
                           {"variants", json::array({{{"student", nullptr}, {"items", json::array({item})}}})}};
    std::istringstream in(document.dump());
    ReadItem read{read_answer_key(in, std::string(item_name)), {}};
    read.checkable = read.key.checkable(read.key.variants().front().items.front());
    return read;
}

std::string answer_of(const json& request) {
    std::string answer = text_member(request, "answer");
    if (answer.size() > max_answer_length) throw Error(fmt::format("answer is longer than {} bytes", max_answer_length));
    return answer;
}

// The response of read and read_answer: the reading with its LaTeX, or why it cannot be read.
json reading_json(const ReadAnswer& read, const Answer& expected) {
    if (const auto* bad = std::get_if<InvalidAnswer>(&read)) {
        return {{"read", nullptr}, {"message", bad->message}, {"position", bad->position}};
    }
    const StudentAnswer& answer = std::get<StudentAnswer>(read);
    json out = {{"read", read_json(answer, expected)}};
    out["read"]["latex"] = print(read_expression(answer, expected), Syntax::Latex);
    return out;
}

json read_call(const json& request) {
    const ReadItem read = read_item(request);
    const CheckResult result = check_answer(read.checkable.solution, answer_of(request), read.checkable.policy());
    if (!result.read) return reading_json(InvalidAnswer{result.message, result.position}, read.checkable.expected());
    return reading_json(*result.read, read.checkable.expected());
}

// An answer read with no key: in the shape of the kind's answers, unlabelled (the
// label comes from the solved answer, which a homework page does not carry).
json read_answer_call(const json& request) {
    const std::string name = text_member(request, "kind");
    const std::optional<Kind> kind = kind_from_name(name);
    if (!kind) throw Error(fmt::format("unknown kind '{}'", name));
    const AnswerShape shape = kind_info(*kind).answer;
    return reading_json(read_answer(answer_of(request), shape), Answer{shape, {}, {}, {}});
}

json check_call(const json& request) {
    const ReadItem read = read_item(request);
    const Solution& solution = read.checkable.solution;
    const std::string answer = answer_of(request);
    const CheckResult result = check_answer(solution, answer, read.checkable.policy());
    // The members in the order `qtutor check --format json` adds them.
    json report = check_result_json(result, solution, false);
    report["item"] = read.checkable.item->id;
    report["kind"] = std::string(kind_info(read.checkable.item->kind).name);
    report["student"] = nullptr;
    report["answer"] = answer;
    report["text"] = render_check_text(result, solution, false);
    return report;
}

json steps_call(const json& request) {
    const ReadItem read = read_item(request);
    const KeyItem& item = *read.checkable.item;
    // As `qtutor solve KIND OPERANDS` shows it, from the operands as the key gives them.
    const Solution solution = solve_told(read_problem(item.kind, item.operands), item.story);
    const PrintOptions options = solve_print_options(solution, false, false);
    return {{"steps", render_text_steps(solution, options)},
            {"text", render_text(solution, options)},
            {"solution", solution_json(solution, options)}};
}

std::uint64_t seed_of(const json& request) {
    const json& v = member(request, "seed");
    if (v.is_number_unsigned()) return v.get<std::uint64_t>();
    if (v.is_string()) {
        const std::string& text = v.get_ref<const std::string&>();
        std::uint64_t seed = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, seed);
        if (!text.empty() && stop == end && error == std::errc()) return seed;
    }
    throw Error(fmt::format("\"seed\" must be a whole number from 0 to {}", UINT64_MAX));
}

json practice_call(const json& request) {
    const GeneratorSpec& spec = generator_spec();
    std::vector<std::string> names;
    const std::string sections = text_member(request, "sections");
    for (std::size_t start = 0; start <= sections.size();) {
        const std::size_t comma = std::min(sections.find(',', start), sections.size());
        names.emplace_back(sections.substr(start, comma - start));
        start = comma + 1;
    }
    const std::string level = text_member(request, "difficulty");
    const auto difficulty = difficulty_from_name(level);
    if (!difficulty) throw Error(fmt::format("unknown difficulty '{}' (easy, medium or hard)", level));
    json exercises = json::array();
    int number = 1;
    for (const SolvedExercise& solved : solved_exercises(resolve_sections(names, spec), 1, *difficulty, spec, seed_of(request))) {
        exercises.push_back({{"item", answer_key_item(solved, number++)},
                             {"prompt", render_prompt(solved.exercise, PromptSyntax::Unicode)},
                             {"prompt_latex", render_prompt(solved.exercise, PromptSyntax::Latex)}});
    }
    return {{"exercises", std::move(exercises)}};
}

json dispatch(const json& request) {
    if (!request.is_object()) throw Error("the request must be a JSON object with a \"call\"");
    const std::string name = text_member(request, "call");
    if (name == "read") return read_call(request);
    if (name == "read_answer") return read_answer_call(request);
    if (name == "check") return check_call(request);
    if (name == "steps") return steps_call(request);
    if (name == "practice") return practice_call(request);
    throw Error(fmt::format("unknown call '{}' (read, read_answer, check, steps or practice)", name));
}

std::string error_json(std::string message) {
    // "item: variants[0].items[0].answer: …" → "item: answer: …"; "…items[0]: no …" → "item: no …".
    if (const auto at = message.find(item_path); at != std::string::npos) {
        const std::size_t after = at + item_path.size();
        const std::size_t separator = message.compare(after, 1, ".") == 0 ? 1 : message.compare(after, 2, ": ") == 0 ? 2 : 0;
        message.erase(at, item_path.size() + separator);
    }
    return json{{"error", std::move(message)}}.dump(-1, ' ', false, json::error_handler_t::replace);
}

} // namespace

std::string call(std::string_view request) {
    try {
        const json parsed = json::parse(request);
        // Bytes that are not UTF-8 (an answer typed in Latin-1) are replaced, as `qtutor check` does.
        return dispatch(parsed).dump(-1, ' ', false, json::error_handler_t::replace);
    } catch (const json::parse_error& e) {
        return error_json(std::string("the request is not JSON: ") + e.what());
    } catch (const Error& e) {
        return error_json(e.what());
    } catch (const std::exception& e) {
        return error_json(std::string("internal error: ") + e.what()); // a bug, said plainly
    }
}

} // namespace qtutor::web
