#include "qtutor/core/practice/practice_session.hpp"

#include <algorithm>
#include <stdexcept>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/generate/solved_exercises.hpp"
#include "qtutor/core/base/random.hpp"
#include "qtutor/core/solve/solve.hpp"

namespace qtutor {

namespace {

constexpr int max_count = 100;
// Draws tried for a problem the session has not shown yet; a tiny range may run
// out late in a long session, and then a problem comes again rather than the
// session failing in the middle.
constexpr int max_fresh_attempts = 200;
// A kind that needs practice comes back as the third exercise from now: far
// enough for the solution just seen not to be copied, near enough to remember.
constexpr std::size_t comeback_distance = 2;

struct Slot {
    std::string section;
    Kind kind;
};

std::size_t count_steps(const std::vector<Step>& steps) {
    std::size_t n = 0;
    for (const Step& s : steps) n += 1 + count_steps(s.substeps);
    return n;
}

} // namespace

std::size_t step_count(const Solution& solution) { return count_steps(solution.steps); }

int PracticeItem::wrong_attempts() const {
    int n = 0;
    for (const PracticeEvent& e : events) {
        if (e.type == PracticeEventType::Answer && e.result.verdict != Verdict::Correct &&
            e.result.verdict != Verdict::Invalid) {
            ++n;
        }
    }
    return n;
}

bool PracticeItem::solved_unaided() const {
    if (outcome != PracticeOutcome::Correct || hints > 0 || steps_shown) return false;
    for (const PracticeEvent& e : events) {
        if (e.type == PracticeEventType::Answer && e.result.verdict != Verdict::Invalid) {
            return e.result.verdict == Verdict::Correct; // the first graded answer
        }
    }
    return false;
}

bool PracticeItem::needs_practice() const {
    return outcome == PracticeOutcome::Skipped || steps_shown || wrong_attempts() > 0;
}

PracticeSession::PracticeSession(PracticeOptions options, const GeneratorSpec& spec)
    : m_options(std::move(options)), m_spec(&spec) {
    if (m_options.count < 1 || m_options.count > max_count) {
        throw Error("the number of exercises must be between 1 and " + std::to_string(max_count) + ", not " +
                    std::to_string(m_options.count));
    }
    std::vector<Slot> slots;
    for (const std::string& selector : m_options.sections) {
        const SectionSelection selection = parse_section_selector(selector, spec);
        for (const Kind kind : selection.kinds) {
            const bool seen = std::any_of(slots.begin(), slots.end(), [&](const Slot& s) { return s.kind == kind; });
            if (!seen) slots.push_back({selection.slug, kind});
        }
    }
    if (slots.empty()) throw Error("no section given to practise");

    // Rounds over the kinds: each round a seeded choice of kinds, shown in the
    // order of the sections (chapter order for all), so a short session still
    // mixes the sections and a long one visits every kind about as often.
    SplitMix64 rng(derive_seed(m_options.seed, "plan"));
    const auto total = static_cast<std::size_t>(m_options.count);
    while (m_pending.size() < total) {
        std::vector<std::size_t> order(slots.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        for (std::size_t i = order.size(); i > 1; --i) {
            const auto j = static_cast<std::size_t>(rng.uniform(0, static_cast<std::int64_t>(i - 1)));
            std::swap(order[i - 1], order[j]);
        }
        order.resize(std::min(order.size(), total - m_pending.size()));
        std::sort(order.begin(), order.end());
        for (const std::size_t i : order) m_pending.push_back({slots[i].section, slots[i].kind, std::nullopt});
    }
    draw_next();
}

void PracticeSession::draw_next() {
    const Planned planned = m_pending.front();
    m_pending.pop_front();
    PracticeItem item;
    item.number = static_cast<int>(m_items.size()) + 1;
    item.seed = derive_seed(m_options.seed, "exercise-" + std::to_string(item.number));
    item.repeat_of = planned.repeat_of;

    const SectionSpec& section = *m_spec->find_section(planned.section);
    const KindSpec& kind_spec = *section.find_kind(planned.kind);
    if (kind_spec.prompt_count() < 1) {
        throw std::logic_error("section " + section.slug + " has no prompt for " + std::string(kind_info(planned.kind).name));
    }
    SplitMix64 rng(item.seed);
    const int prompt = static_cast<int>(rng.uniform(0, kind_spec.prompt_count() - 1));
    const OperandForm form = kind_spec.prompt_forms[static_cast<std::size_t>(prompt)];
    Problem problem = draw_problem(planned.kind, m_options.difficulty, *m_spec, rng, form);
    for (int attempt = 1; attempt < max_fresh_attempts && m_used.contains(canonical_key(problem)); ++attempt) {
        problem = draw_problem(planned.kind, m_options.difficulty, *m_spec, rng, form);
    }
    m_used.insert(canonical_key(problem));
    item.solution = solve_told(problem, kind_spec.story);
    item.exercise = Exercise{section.slug + "-" + std::to_string(item.number), section.slug, std::move(problem), prompt,
                             kind_spec.story};
    m_items.push_back(std::move(item));
}

const PracticeItem& PracticeSession::current() const {
    if (m_over || m_items.empty()) throw std::logic_error("the practice session is over");
    return m_items.back();
}

PracticeItem& PracticeSession::open_item() {
    if (m_over || m_items.empty() || m_items.back().outcome != PracticeOutcome::Open) {
        throw std::logic_error("no open exercise in the practice session");
    }
    return m_items.back();
}

const CheckResult& PracticeSession::answer(std::string_view text) {
    PracticeItem& item = open_item();
    PracticeEvent event;
    event.type = PracticeEventType::Answer;
    event.text = std::string(text);
    event.result = check_answer(item.exercise.problem, item.solution.answer, text,
                                default_check_policy(item.exercise.problem.kind));
    if (event.result.verdict == Verdict::Correct) item.outcome = PracticeOutcome::Correct;
    item.events.push_back(std::move(event));
    return item.events.back().result;
}

std::optional<std::size_t> PracticeSession::hint() {
    PracticeItem& item = open_item();
    if (item.hints >= step_count(item.solution) || item.steps_shown) return std::nullopt;
    ++item.hints;
    PracticeEvent event;
    event.type = PracticeEventType::Hint;
    event.step = item.hints;
    item.events.push_back(std::move(event));
    return item.hints;
}

void PracticeSession::show_steps() {
    PracticeItem& item = open_item();
    item.steps_shown = true;
    PracticeEvent event;
    event.type = PracticeEventType::Steps;
    item.events.push_back(std::move(event));
}

void PracticeSession::skip() {
    PracticeItem& item = open_item();
    item.outcome = PracticeOutcome::Skipped;
    PracticeEvent event;
    event.type = PracticeEventType::Skip;
    item.events.push_back(std::move(event));
}

bool PracticeSession::next() {
    if (m_over || m_items.empty() || m_items.back().outcome == PracticeOutcome::Open) {
        throw std::logic_error("the current exercise is not over");
    }
    const PracticeItem& done = m_items.back();
    bool comes_back = false;
    if (!done.repeat_of && done.needs_practice()) {
        const Kind kind = done.exercise.problem.kind;
        const bool coming = std::any_of(m_pending.begin(), m_pending.end(), [&](const Planned& p) { return p.kind == kind; });
        if (!coming) {
            const auto at = m_pending.begin() + static_cast<std::ptrdiff_t>(std::min(comeback_distance, m_pending.size()));
            m_pending.insert(at, Planned{done.exercise.section, kind, done.number});
        }
        comes_back = true;
    }
    if (m_pending.empty()) {
        m_over = true;
    } else {
        draw_next();
    }
    return comes_back;
}

void PracticeSession::end(PracticeEnd reason) {
    if (m_over) return;
    m_ended_by = reason;
    if (!m_items.empty() && m_items.back().outcome == PracticeOutcome::Open) m_items.back().outcome = PracticeOutcome::Unfinished;
    m_over = true;
}

PracticeSummary PracticeSession::summary() const {
    PracticeSummary s;
    std::set<std::string, std::less<>> review;
    for (const PracticeItem& item : m_items) {
        ++s.shown;
        if (item.outcome == PracticeOutcome::Correct) ++s.correct;
        if (item.solved_unaided()) ++s.first_try;
        if (item.outcome == PracticeOutcome::Skipped) ++s.skipped;
        s.hints += static_cast<int>(item.hints);
        if (item.steps_shown) ++s.solutions_shown;
        for (const PracticeEvent& e : item.events) {
            if (e.type != PracticeEventType::Answer) continue;
            if (e.result.verdict == Verdict::Invalid) {
                ++s.invalid_attempts;
                continue;
            }
            if (e.result.verdict != Verdict::Correct) ++s.wrong_attempts;
            if (!e.result.mistake) continue;
            auto it = std::find_if(s.mistakes.begin(), s.mistakes.end(), [&](const auto& m) { return m.first == *e.result.mistake; });
            if (it == s.mistakes.end()) {
                s.mistakes.emplace_back(*e.result.mistake, 1);
            } else {
                ++it->second;
            }
        }
        // An exercise left at the prompt untouched says nothing about the section.
        const bool touched = !item.events.empty();
        if (touched && !item.solved_unaided()) review.insert(item.exercise.section);
    }
    for (const SectionSpec& section : m_spec->sections) {
        if (review.contains(section.slug)) s.review.push_back(section.slug);
    }
    return s;
}

} // namespace qtutor
