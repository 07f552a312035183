#pragma once

#include <cstdint>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace qtutor::cli {

// `qtutor practice [--sections ...] [--difficulty ...] [--count N] [--seed S]
// [--log session.json [--force]]`: an interactive tutor in the terminal.
struct PracticeCommandOptions {
    std::vector<std::string> sections{"all"};
    std::string difficulty = "medium";
    int count = 5;
    std::optional<std::uint64_t> seed; // drawn at random (and shown) when not given
    std::string log;                   // the session as JSON, written at the end
    bool force = false;
};

// Adds the `practice` subcommand to app; when chosen, runs it on the process's
// standard input and output and stores its exit status in *status.
void setup_practice(CLI::App& app, int* status);

// Runs a session: shows one exercise at a time, reads answers and commands
// (hint, steps, skip, quit, help) from `in` (with line editing on the terminal
// when `interactive`), prints the replies and at the end the summary to `out`,
// and writes the log. Ends at the last exercise, quit, the end of the input or
// Ctrl-C. Returns 0. Throws qtutor::Error for bad options or a log file that
// exists already (without force), before the session starts.
int run_practice(const PracticeCommandOptions& options, std::istream& in, std::ostream& out, bool interactive);

} // namespace qtutor::cli
