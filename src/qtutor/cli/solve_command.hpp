#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace qtutor::cli {

// `qtutor solve KIND OPERANDS... [--format text|md|latex|json] [--rationalize]`.
struct SolveOptions {
    std::string kind;
    std::vector<std::string> operands;
    std::string format = "text";
    bool rationalize = false;
};

// Adds the `solve` subcommand to app; when it is chosen, runs it and stores
// its exit status in *status.
void setup_solve(CLI::App& app, int* status);

// Solves and prints the worked solution to out. Throws qtutor::Error (and
// its InputError/MathError) for bad input; returns the exit status.
int run_solve(const SolveOptions& options, std::ostream& out);

// The list of kinds with a runnable example each, for --help.
std::string kinds_help();

} // namespace qtutor::cli
