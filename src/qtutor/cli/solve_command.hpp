#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

namespace qtutor::cli {

// `qtutor solve KIND OPERANDS... [--format text|md|latex|json] [--rationalize]`.
struct SolveOptions {
    std::string kind;
    std::vector<std::string> operands;
    std::string format = "text";
    bool rationalize = false;
    bool fractions = false; // exact fractions even when the operands were decimals
};

// Adds the `solve` subcommand to app; when it is chosen, runs it and stores
// its exit status in *status.
void setup_solve(CLI::App& app, int* status);

// Solves and prints the worked solution to out. Throws qtutor::Error (and
// its InputError/MathError) for bad input; returns the exit status.
int run_solve(const SolveOptions& options, std::ostream& out);

// The list of kinds with a runnable example each, for --help.
std::string kinds_help();

// The operands of an example, each quoted for the shell where it needs it:
// `"[2,1,0,1]" 90`.
std::string shell_quoted_operands(std::string_view operands);

} // namespace qtutor::cli
