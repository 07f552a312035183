#include "qtutor/render/practice/practice_log.hpp"

#include <stdexcept>

#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/render/report/check_report.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"
#include "qtutor/version.hpp"

namespace qtutor {

namespace {

using nlohmann::json;

std::string_view outcome_key(PracticeOutcome outcome) {
    switch (outcome) {
    case PracticeOutcome::Open: return "open";
    case PracticeOutcome::Correct: return "correct";
    case PracticeOutcome::Skipped: return "skipped";
    case PracticeOutcome::Unfinished: return "unfinished";
    }
    throw std::logic_error("unknown practice outcome");
}

json event_json(const PracticeEvent& event, const Solution& solution) {
    switch (event.type) {
    case PracticeEventType::Answer:
        return {{"type", "answer"}, {"text", event.text}, {"check", check_result_json(event.result, solution, false)}};
    case PracticeEventType::Hint: return {{"type", "hint"}, {"step", event.step}};
    case PracticeEventType::Steps: return {{"type", "steps"}};
    case PracticeEventType::Skip: return {{"type", "skip"}};
    }
    throw std::logic_error("unknown practice event");
}

json item_json(const PracticeItem& item) {
    json events = json::array();
    for (const PracticeEvent& e : item.events) events.push_back(event_json(e, item.solution));
    return {{"number", item.number},
            {"seed", std::to_string(item.seed)},
            {"repeat_of", item.repeat_of ? json(*item.repeat_of) : json(nullptr)},
            {"outcome", outcome_key(item.outcome)},
            {"solved_unaided", item.solved_unaided()},
            {"hints", item.hints},
            {"steps_shown", item.steps_shown},
            {"step_count", step_count(item.solution)},
            {"key", answer_key_item(SolvedExercise{item.exercise, item.solution}, item.number)},
            {"events", std::move(events)}};
}

json summary_json(const PracticeSummary& s) {
    json mistakes = json::array();
    for (const auto& [key, n] : s.mistakes) mistakes.push_back({{"key", key}, {"count", n}});
    return {{"shown", s.shown},
            {"correct", s.correct},
            {"first_try", s.first_try},
            {"skipped", s.skipped},
            {"wrong_attempts", s.wrong_attempts},
            {"invalid_attempts", s.invalid_attempts},
            {"hints", s.hints},
            {"solutions_shown", s.solutions_shown},
            {"mistakes", std::move(mistakes)},
            {"review", s.review}};
}

} // namespace

std::string_view practice_end_key(PracticeEnd end) {
    switch (end) {
    case PracticeEnd::Finished: return "finished";
    case PracticeEnd::Quit: return "quit";
    case PracticeEnd::EndOfInput: return "end_of_input";
    case PracticeEnd::Interrupted: return "interrupted";
    }
    throw std::logic_error("unknown practice end");
}

json practice_log_json(const PracticeSession& session) {
    const PracticeOptions& o = session.options();
    json exercises = json::array();
    for (const PracticeItem& item : session.items()) exercises.push_back(item_json(item));
    return {{"schema", "qtutor-practice-log"},
            {"version", practice_log_version},
            {"generator", std::string(program_version)},
            {"options",
             {{"seed", std::to_string(o.seed)},
              {"sections", o.sections},
              {"difficulty", difficulty_name(o.difficulty)},
              {"count", o.count}}},
            {"ended_by", practice_end_key(session.over() ? session.ended_by() : PracticeEnd::Finished)},
            {"exercises", std::move(exercises)},
            {"summary", summary_json(session.summary())}};
}

std::string practice_log_text(const PracticeSession& session) {
    return practice_log_json(session).dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

} // namespace qtutor
