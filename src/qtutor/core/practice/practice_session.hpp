#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/model/exercise.hpp"
#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/core/model/solution.hpp"

namespace qtutor {

// What a practice session is made from.
struct PracticeOptions {
    std::vector<std::string> sections; // section selectors, as resolve_sections writes them
    Difficulty difficulty = Difficulty::Medium;
    // The number of exercises planned. A kind answered wrong, skipped or solved
    // only after the whole solution was shown comes back once more, so a session
    // shows between count and 2·count exercises (see PracticeSession::next).
    int count = 5;
    std::uint64_t seed = 1;
};

// What the student did at the prompt of one exercise, in order.
enum class PracticeEventType {
    Answer, // a graded or unreadable answer (result.verdict says which)
    Hint,   // the next step of the worked solution was revealed
    Steps,  // the whole worked solution was shown
    Skip,   // the exercise was given up
};

struct PracticeEvent {
    PracticeEventType type = PracticeEventType::Answer;
    std::string text;            // Answer: what the student typed
    CheckResult result;          // Answer: the checker's verdict
    std::size_t step = 0;        // Hint: the 1-based step revealed (of step_count)
};

// How an exercise ended: answered right (at last), skipped, or left when the
// session ended (quit, end of input, Ctrl-C).
enum class PracticeOutcome { Open, Correct, Skipped, Unfinished };

// One exercise as the session showed it, with everything done at its prompt.
struct PracticeItem {
    int number = 0; // 1-based, in the order shown
    std::uint64_t seed = 0; // the exercise's own seed: derive_seed(session seed, "exercise-<number>")
    Exercise exercise;
    Solution solution;
    // The number of the exercise this one comes back for (new numbers, same kind).
    std::optional<int> repeat_of;
    std::vector<PracticeEvent> events;
    std::size_t hints = 0; // steps revealed so far by Hint
    bool steps_shown = false;
    PracticeOutcome outcome = PracticeOutcome::Open;

    // Graded answers (not the unreadable ones) that were not correct.
    int wrong_attempts() const;
    // Correct at the first graded answer, with no hint and without the whole solution.
    bool solved_unaided() const;
    // Whether the kind should come back: answered wrong, skipped, or the whole solution shown.
    bool needs_practice() const;
};

// Why a session ended.
enum class PracticeEnd {
    Finished,   // every exercise was done
    Quit,       // the student typed quit
    EndOfInput, // Ctrl-D, or the end of piped input
    Interrupted // Ctrl-C
};

// The session's totals, for the summary and the log.
struct PracticeSummary {
    int shown = 0;       // exercises shown
    int correct = 0;     // answered right in the end
    int first_try = 0;   // of those, right at the first answer, unaided
    int skipped = 0;
    int wrong_attempts = 0; // graded answers that were not correct
    int invalid_attempts = 0; // answers that could not be read (not counted against the student)
    int hints = 0;       // steps revealed by hint
    int solutions_shown = 0; // exercises whose whole solution was shown
    // Mistake keys (content/mistakes.json) in order of first occurrence, with how often each was made.
    std::vector<std::pair<std::string, int>> mistakes;
    // Section slugs, in chapter order, with an exercise not solved unaided.
    std::vector<std::string> review;
};

// The number of steps a worked solution has, counting nested ones, in the
// order they are printed (1., 2., 2.1, 2.2, 3.): what `hint` reveals one by one.
std::size_t step_count(const Solution& solution);

// An interactive practice session as pure data and rules, without any I/O: the
// exercises drawn from the seed, what the student does at each, and the
// adaptive rule that brings a kind back. The same options and the same actions
// give the same session.
class PracticeSession {
public:
    // Plans the session and draws its first exercise. Throws qtutor::Error for
    // an unknown section selector or a count outside 1..100.
    PracticeSession(PracticeOptions options, const GeneratorSpec& spec);

    // The options the session was made from.
    const PracticeOptions& options() const { return m_options; }

    // The exercise at the prompt. Throws std::logic_error when the session is over.
    const PracticeItem& current() const;
    // Every exercise shown so far, in order (the current one last).
    const std::vector<PracticeItem>& items() const { return m_items; }
    // Exercises still to come after the current one (it grows when a kind comes back).
    std::size_t remaining() const { return m_pending.size(); }
    // Whether the session is over (every exercise done, or end() called).
    bool over() const { return m_over; }
    // Why it ended; Finished while it goes on.
    PracticeEnd ended_by() const { return m_ended_by; }

    // Checks the answer to the current exercise and records it. Correct ends the
    // exercise; an unreadable answer (Invalid) is recorded but does not count.
    // Never throws for what the student writes; std::logic_error when the
    // current exercise is over.
    const CheckResult& answer(std::string_view text);
    // Reveals the next step; returns its 1-based number, or nothing when every
    // step is already shown (then nothing is recorded).
    std::optional<std::size_t> hint();
    // Records that the whole worked solution was shown (every step counts as revealed).
    void show_steps();
    // Gives the current exercise up.
    void skip();

    // After the current exercise ended (Correct or Skipped): schedules its kind
    // to come back when it needs practice, then moves to the next exercise, or
    // ends the session when none is left. Returns whether the kind was scheduled
    // to come back. Throws std::logic_error while the exercise is open.
    //
    // The adaptive rule: an exercise of the plan (not one that came back itself)
    // that needs practice brings its kind back once, with new numbers, as the
    // third exercise from now (sooner when fewer are left), unless an exercise
    // of that kind is still to come anyway. So --count exercises are planned and
    // at most --count more come back: every session ends.
    bool next();

    // Ends the session now (quit, end of input, Ctrl-C): an open exercise is
    // Unfinished. Does nothing when the session is over already.
    void end(PracticeEnd reason);

    // The totals so far.
    PracticeSummary summary() const;

private:
    struct Planned {
        std::string section;
        Kind kind;
        std::optional<int> repeat_of;
    };

    void draw_next();
    PracticeItem& open_item();

    PracticeOptions m_options;
    const GeneratorSpec* m_spec;
    std::deque<Planned> m_pending;
    std::vector<PracticeItem> m_items;
    std::set<std::string, std::less<>> m_used; // canonical keys of the problems shown
    bool m_over = false;
    PracticeEnd m_ended_by = PracticeEnd::Finished;
};

} // namespace qtutor
