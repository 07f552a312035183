#include "qtutor/render/practice/practice_text.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/render/print/answer_display.hpp"
#include "qtutor/render/key/policy_text.hpp"
#include "qtutor/render/report/check_report.hpp"
#include "qtutor/catalog/mistake_catalog.hpp"
#include "qtutor/catalog/phrase_source.hpp"
#include "qtutor/render/solution/prompt_renderer.hpp"
#include "qtutor/render/solution/text_renderer.hpp"
#include "qtutor/render/text/text_width.hpp"

namespace qtutor {

namespace {

constexpr std::size_t page_width = 80;
constexpr std::string_view no_break_space = "\u00A0";

// Words wrapped at 80 columns, but never inside (…), […] or ⟨…⟩: a
// quaternion or a vector stays on one line. Spaces inside brackets become
// no-break spaces while wrapping (wrap_words breaks only at ' ').
std::string wrap_keeping_brackets(std::string_view text, std::string_view first_prefix, std::size_t indent) {
    std::string guarded;
    int depth = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '(' || c == '[') ++depth;
        if ((c == ')' || c == ']') && depth > 0) --depth;
        if (text.substr(i).starts_with("\u27E8")) ++depth;
        if (text.substr(i).starts_with("\u27E9") && depth > 0) --depth;
        if (c == ' ' && depth > 0) {
            guarded += no_break_space;
        } else {
            guarded += c;
        }
    }
    const std::string wrapped = wrap_words(guarded, first_prefix, indent, page_width);
    std::string out;
    for (std::size_t i = 0; i < wrapped.size(); ++i) {
        if (std::string_view(wrapped).substr(i).starts_with(no_break_space)) {
            out += ' ';
            i += no_break_space.size() - 1;
        } else {
            out += wrapped[i];
        }
    }
    return out;
}

std::string kind_title(const PracticeItem& item) { return solution_title(item.solution, catalog_phrase); }

std::string answer_line(const PracticeItem& item) {
    return "Answer: " + print(answer_expression(item.solution.answer), Syntax::Unicode) + "\n";
}

std::string plural(int n, std::string_view one, std::string_view many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
}

std::string sections_text(const PracticeOptions& options, const GeneratorSpec& spec) {
    // `all`: every section but the optional ones, each whole, in any order.
    std::vector<std::string> given = options.sections;
    std::vector<std::string> all = resolve_sections({"all"}, spec);
    std::sort(given.begin(), given.end());
    std::sort(all.begin(), all.end());
    if (given == all) return "all sections";
    std::string text;
    for (const auto& selector : options.sections) {
        const SectionSelection selection = parse_section_selector(selector, spec);
        const SectionSpec& section = *spec.find_section(selection.slug);
        std::string part = section.chapter;
        if (selection.kinds.size() < section.kinds.size()) {
            std::string kinds;
            for (const Kind k : selection.kinds) kinds += (kinds.empty() ? "" : ", ") + std::string(kind_info(k).name);
            part += " (" + kinds + ")";
        }
        text += (text.empty() ? "" : ", ") + part;
    }
    return (options.sections.size() == 1 ? "section " : "sections ") + text;
}

} // namespace

std::string practice_welcome(const PracticeOptions& options, const GeneratorSpec& spec) {
    std::string out = wrap_words(fmt::format("qtutor practice: {} from {}, {}, seed {}.",
                                             plural(options.count, "exercise", "exercises"), sections_text(options, spec),
                                             difficulty_name(options.difficulty), options.seed),
                                 "", 0, page_width);
    out += wrap_words("Type your answer in any notation ([1, 2, 3, 4], 1 + 2i + 3j + 4k, √2/2, 65.9°), "
                      "or hint, steps, skip, quit, help.",
                      "", 0, page_width);
    // The numbers of the policy the session checks with (every kind's default has them).
    out += wrap_words(answering_policy(CheckPolicy{}), "", 0, page_width);
    return out;
}

std::string practice_help() {
    return "Commands:\n"
           "  hint    the next step of the worked solution, one at a time\n"
           "  steps   the whole worked solution\n"
           "  skip    give this exercise up and see its answer\n"
           "  quit    end the session with its summary (so do Ctrl-D and Ctrl-C)\n"
           "  help    this list\n"
           "Answers: quaternions [1, 2, 3, 4], 1 + 2i + 3j + 4k or [1, (2, 3, 4)]; vectors\n"
           "(1, 2, 3); numbers 3, -1/3, 0.25, sqrt(2)/2, √2/2, 2√3; angles 65.9°, 1.15 rad,\n"
           "pi/2; matrices [[1, 0, 0], [0, 1, 0], [0, 0, 1]]; parts 5, (3, 1, 7).\n"
           "Decimals count with 3 significant figures.\n";
}

std::string practice_exercise(const PracticeItem& item, std::size_t total) {
    const KindInfo& info = kind_info(item.exercise.problem.kind);
    std::string header = fmt::format("Exercise {} of {} \u00B7 {} ({})", item.number, total, kind_title(item), info.section);
    if (item.repeat_of) header += ", again with new numbers";
    std::string out = wrap_words(header, "", 0, page_width);
    out += wrap_keeping_brackets(render_prompt(item.exercise, PromptSyntax::Unicode), "", 0);
    return out;
}

std::string practice_verdict(const PracticeItem& item, const CheckResult& result) {
    std::string out = render_check_text(result, item.solution, false);
    if (result.verdict == Verdict::Correct) {
        out += "\nRight. The solution in short:\n" + practice_short_solution(item);
        return out;
    }
    const std::size_t steps = step_count(item.solution);
    std::string next;
    if (item.steps_shown || item.hints >= steps) {
        next = "Not yet. Try again, or type skip.";
    } else {
        next = fmt::format("Not yet. Try again, or type hint (step {} of {}), steps or skip.", item.hints + 1, steps);
    }
    out += wrap_words(next, "", 0, page_width);
    return out;
}

std::string practice_unreadable(std::string_view text, const CheckResult& result) {
    std::string out = wrap_words("Cannot read that: " + result.message, "", 0, page_width);
    out += text_with_caret(text, result.position);
    out += "That does not count; try again.\n";
    return out;
}

std::string practice_hint(const PracticeItem& item, std::size_t step) {
    const std::vector<std::string> blocks = render_text_steps(item.solution);
    if (step < 1 || step > blocks.size()) throw std::out_of_range("practice_hint: no such step");
    return fmt::format("Hint {} of {}:\n", step, blocks.size()) + blocks[step - 1];
}

std::string practice_no_more_hints(const PracticeItem& item) {
    if (item.steps_shown) return "The whole solution is shown above. Type your answer, or skip.\n";
    return wrap_words(fmt::format("Every step is shown ({} of {}): the last one gives the answer. Type your "
                                  "answer, steps for the whole solution, or skip.",
                                  item.hints, step_count(item.solution)),
                      "", 0, page_width);
}

std::string practice_steps(const PracticeItem& item) { return render_text(item.solution); }

std::string practice_short_solution(const PracticeItem& item) {
    std::string out;
    for (const std::string& block : render_text_steps(item.solution)) {
        if (!block.empty() && block.front() != ' ') out += block; // top-level steps start at the margin
    }
    return out + answer_line(item);
}

std::string practice_skipped(const PracticeItem& item) { return "Skipped. " + answer_line(item); }

std::string practice_comes_back(const PracticeItem& item) {
    return wrap_words(kind_title(item) + " comes back later with new numbers.", "", 0, page_width);
}

std::string practice_summary(const PracticeSummary& s, const GeneratorSpec& spec) {
    std::string out = "Summary\n";
    std::string score = fmt::format("Score: {} of {} right, {} at the first try without help", s.correct,
                                    plural(s.shown, "exercise", "exercises"), s.first_try);
    if (s.skipped > 0) score += fmt::format("; {} skipped", s.skipped);
    out += wrap_words(score + ".", "", 7, page_width);
    out += wrap_words(fmt::format("Answers: {} wrong, {} unreadable (not counted).", s.wrong_attempts,
                                  s.invalid_attempts),
                      "", 9, page_width);
    out += wrap_words(fmt::format("Hints used: {}; whole solutions shown: {}.", s.hints, s.solutions_shown), "", 12,
                      page_width);
    if (s.mistakes.empty()) {
        out += "Mistakes: none named.\n";
    } else {
        out += "Mistakes:\n";
        for (const auto& [key, n] : s.mistakes) {
            out += wrap_words(fmt::format("{} (\u00D7{})", mistake_text(key).name, n), "  ", 4, page_width);
        }
    }
    if (s.review.empty()) {
        out += "Sections to review: none.\n";
    } else {
        out += "Sections to review:\n";
        for (const std::string& slug : s.review) {
            const SectionSpec* section = spec.find_section(slug);
            if (section == nullptr) throw std::logic_error("practice_summary: unknown section " + slug);
            out += fmt::format("  {} {}\n", section->chapter, section->title);
            out += wrap_keeping_brackets(section->rule.text, "    ", 4);
        }
    }
    return out;
}

} // namespace qtutor
