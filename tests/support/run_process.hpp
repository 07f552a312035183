#pragma once

#include <string>
#include <vector>

namespace qtutor::testing {

// What a finished child process left: its exit status and what it printed.
struct ProcessResult {
    int status = -1;
    std::string out;
    std::string err;
};

// Runs the program with the arguments (no shell), optionally feeding `input`
// on its standard input, and waits for it. `environment` ("NAME=value"
// entries) replaces the inherited environment when it is not empty.
ProcessResult run_process(const std::string& program, const std::vector<std::string>& arguments,
                          const std::string& input = {}, const std::vector<std::string>& environment = {});

} // namespace qtutor::testing
