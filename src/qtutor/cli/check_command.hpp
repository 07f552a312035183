#pragma once

#include <optional>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

namespace qtutor::cli {

// `qtutor check --key answer-key.json --item ID [--student ID] --answer TEXT
// [--format text|json] [--show-steps]`.
struct CheckOptions {
    std::string key;
    std::string item;
    std::optional<std::string> student;
    std::string answer;
    std::string format = "text";
    bool show_steps = false;
};

// Adds the `check` subcommand to app; when it is chosen, runs it and stores its
// exit status in *status.
void setup_check(CLI::App& app, int* status);

// Checks the answer against the key's item and prints how it was read, the
// verdict, the score and the feedback to out. Returns 0 for a correct answer and
// 1 for one that is not fully correct. An answer that cannot be read gives 2: in
// text, the reader's message and a caret on err; in JSON, the result on out.
// Throws qtutor::Error for a bad key, an unknown or missing student, or an unknown item.
int run_check(const CheckOptions& options, std::ostream& out, std::ostream& err);

} // namespace qtutor::cli
