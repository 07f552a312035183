#include "qtutor/cli/check_command.hpp"

#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "qtutor/cli/error_report.hpp"
#include "qtutor/cli/input_text.hpp"
#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/input/answer_reader.hpp"
#include "qtutor/render/key/answer_key_reader.hpp"
#include "qtutor/render/report/check_report.hpp"
#include "qtutor/render/text/text_width.hpp"

namespace qtutor::cli {

namespace {

std::string item_list(const KeyVariant& variant) {
    std::string out;
    for (const auto& item : variant.items) out += (out.empty() ? "" : ", ") + item.id;
    return out;
}

int exit_status(Verdict verdict) {
    switch (verdict) {
    case Verdict::Correct: return 0;
    case Verdict::PartiallyCorrect:
    case Verdict::Incorrect: return 1;
    case Verdict::Invalid: return 2;
    }
    return 2;
}

} // namespace

void setup_check(CLI::App& app, int* status) {
    auto options = std::make_shared<CheckOptions>();
    CLI::App* check = app.add_subcommand("check", "Check a student's answer to an item of an answer key");
    check->add_option("--key", options->key, "The JSON answer key that qtutor sheet wrote (answer-key.json)")->required();
    check->add_option("--item", options->item, "The item's id in the key, e.g. product-1")->required();
    check->add_option("--student", options->student, "The student's id; required when the key has several students");
    check->add_option("--answer", options->answer, "The answer as the student wrote it, e.g. \"[4, 3, 4, 7]\"")
        ->required();
    check->add_option("-f,--format", options->format, "Output format")
        ->check(CLI::IsMember({"text", "json"}))
        ->capture_default_str();
    check->add_flag("--show-steps", options->show_steps, "Also show the worked solution");
    check->footer("Exit status: 0 correct, 1 not fully correct, 2 an answer that cannot be read or a bad key.");
    check->callback([options, status] { *status = run_check(*options, std::cout, std::cerr); });
}

int run_check(const CheckOptions& options, std::ostream& out, std::ostream& err) {
    check_length(options.answer, max_answer_length, "--answer");
    AnswerKeyScope scope;
    scope.student = options.student;
    scope.first_variant_only = !options.student;
    const AnswerKey key = read_answer_key(std::filesystem::path(options.key), scope);
    const KeyVariant& variant = key.variant(options.student);
    const KeyItem* item = variant.find_item(options.item);
    if (!item) {
        const std::string whose = variant.student ? fmt::format(" for student {}", variant.student->id) : "";
        throw Error(fmt::format("{} has no item '{}'{} (items: {})", key.file_name(), options.item, whose,
                                item_list(variant)));
    }
    const CheckableItem checkable = key.checkable(*item);
    const CheckResult result = check_answer(checkable.solution, options.answer, checkable.policy());

    if (options.format == "json") {
        nlohmann::json report = check_result_json(result, checkable.solution, options.show_steps);
        report["item"] = item->id;
        report["kind"] = std::string(kind_info(item->kind).name);
        report["student"] = variant.student ? nlohmann::json(variant.student->id) : nlohmann::json(nullptr);
        report["answer"] = options.answer;
        // Bytes that are not UTF-8 (an answer typed in Latin-1) are replaced, not fatal.
        out << report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    } else if (result.verdict == Verdict::Invalid) {
        report_input_error(err, InputError("the answer cannot be read: " + result.message, options.answer, result.position));
    } else {
        out << terminal_text(render_check_text(result, checkable.solution, options.show_steps));
    }
    return exit_status(result.verdict);
}

} // namespace qtutor::cli
