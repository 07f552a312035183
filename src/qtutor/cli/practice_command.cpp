#include "qtutor/cli/practice_command.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>

#include <fmt/format.h>

#include "qtutor/cli/input_text.hpp"
#include "qtutor/cli/line_reader.hpp"
#include "qtutor/cli/output_files.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/practice/practice_session.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/render/practice/practice_log.hpp"
#include "qtutor/render/practice/practice_text.hpp"
#include "qtutor/render/text/text_width.hpp"

namespace qtutor::cli {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view prompt = "answer> ";

enum class Command { None, Hint, Steps, Skip, Quit, Help };

// A command word, whatever its case and the spaces around it; None for an answer.
Command command_of(std::string_view line) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos) return Command::None;
    const auto last = line.find_last_not_of(" \t");
    std::string word(line.substr(first, last - first + 1));
    std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (word == "hint") return Command::Hint;
    if (word == "steps") return Command::Steps;
    if (word == "skip") return Command::Skip;
    if (word == "quit" || word == "exit") return Command::Quit;
    if (word == "help" || word == "?") return Command::Help;
    return Command::None;
}

bool is_blank(std::string_view line) { return line.find_first_not_of(" \t") == std::string_view::npos; }

// Where the log goes: its folder (created when missing) and its file name.
struct LogTarget {
    fs::path folder;
    fs::path name;
};

LogTarget log_target(const std::string& log) {
    const fs::path path(log);
    if (path.filename().empty() || path.filename() == "." || path.filename() == ".." || fs::is_directory(path)) {
        throw Error(fmt::format("--log needs a file name, not the folder '{}'", log));
    }
    return {path.parent_path().empty() ? fs::path(".") : path.parent_path(), path.filename()};
}

std::uint64_t random_seed() {
    std::random_device device;
    return (static_cast<std::uint64_t>(device()) << 32 | device()) % 1'000'000'000ULL; // short enough to type again
}

} // namespace

void setup_practice(CLI::App& app, int* status) {
    auto options = std::make_shared<PracticeCommandOptions>();
    CLI::App* practice = app.add_subcommand("practice", "Practise alone: exercises one at a time, hints step by step");
    practice->add_option("--sections", options->sections,
                         "Sections, chapter numbers or kinds, comma-separated (all, norm, 5.c, product, ...)")
        ->delimiter(',')
        ->capture_default_str();
    practice->add_option("--difficulty", options->difficulty, "easy, medium or hard")
        ->check(CLI::IsMember({"easy", "medium", "hard"}))
        ->capture_default_str();
    practice->add_option("--count", options->count,
                         "Exercises planned; a kind answered wrong or skipped comes back once more")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    add_seed_option(*practice, options->seed, "Seed: the same seed and answers give the same session (default: random)");
    practice->add_option("--log", options->log, "Write the whole session as JSON to this file at the end");
    practice->add_flag("--force", options->force, "Overwrite the log file if it exists");
    practice->footer("At the prompt: an answer, or hint, steps, skip, quit, help. Ctrl-D and Ctrl-C end the session "
                     "with its summary.");
    practice->callback([options, status] { *status = run_practice(*options, std::cin, std::cout, on_terminal()); });
}

int run_practice(const PracticeCommandOptions& options, std::istream& in, std::ostream& out, bool interactive) {
    const GeneratorSpec& spec = generator_spec();
    PracticeOptions session_options;
    session_options.sections = resolve_sections(options.sections, spec);
    session_options.difficulty = *difficulty_from_name(options.difficulty);
    session_options.count = options.count;
    session_options.seed = options.seed ? *options.seed : random_seed();

    // The log's place is checked before the session: the student's work is never lost at the end.
    // The folder is not held during the session: others may write their logs beside it.
    std::optional<LogTarget> target;
    if (!options.log.empty()) {
        target = log_target(options.log);
        OutputFiles(target->folder, options.force).refuse_existing({target->name});
    }
    PracticeSession session(session_options, spec);

    LineReader reader(in, out, interactive);
    out << practice_welcome(session_options, spec) << '\n';
    out << practice_exercise(session.current(), session.items().size() + session.remaining());
    while (!session.over()) {
        const std::optional<std::string> line = reader.read(prompt);
        if (!line) {
            session.end(reader.interrupted() ? PracticeEnd::Interrupted : PracticeEnd::EndOfInput);
            break;
        }
        bool done = false;
        switch (command_of(*line)) {
        case Command::Help: out << practice_help(); break;
        case Command::Quit: session.end(PracticeEnd::Quit); break;
        case Command::Hint:
            if (const auto step = session.hint()) {
                out << practice_hint(session.current(), *step);
            } else {
                out << practice_no_more_hints(session.current());
            }
            break;
        case Command::Steps:
            session.show_steps();
            out << practice_steps(session.current());
            break;
        case Command::Skip:
            session.skip();
            out << practice_skipped(session.current());
            done = true;
            break;
        case Command::None: {
            if (is_blank(*line)) {
                out << "Type your answer, or help for the commands.\n";
                break;
            }
            const CheckResult& result = session.answer(*line);
            if (result.verdict == Verdict::Invalid) {
                out << terminal_text(practice_unreadable(*line, result));
            } else {
                out << terminal_text(practice_verdict(session.current(), result));
                done = result.verdict == Verdict::Correct;
            }
            break;
        }
        }
        if (!done) continue;
        const std::string comes_back = practice_comes_back(session.current());
        if (session.next()) out << comes_back;
        if (!session.over()) out << '\n' << practice_exercise(session.current(), session.items().size() + session.remaining());
    }

    out << '\n' << practice_summary(session.summary(), spec);
    out.flush();
    if (target) {
        OutputFiles files(target->folder, options.force);
        files.refuse_existing({target->name});
        files.write(target->name, practice_log_text(session));
        files.commit();
        std::cerr << fmt::format("qtutor: wrote {}\n", options.log);
    }
    return 0;
}

} // namespace qtutor::cli
