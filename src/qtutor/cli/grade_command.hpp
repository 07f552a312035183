#pragma once

#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

#include "qtutor/cli/input_text.hpp"

namespace qtutor::cli {

// `qtutor grade --key answer-key.json --answers answers.csv [--out grades.csv]
// [--report report.md] [--force]`.
struct GradeOptions {
    std::string key;
    std::string answers; // CSV with the columns student_id, item, answer
    std::string out;     // grades.csv; empty: standard output
    std::string report;  // the Markdown class report; empty: none
    bool force = false;
    Encoding encoding = Encoding::Utf8; // of the answers
};

// Adds the `grade` subcommand to app; when it is chosen, runs it and stores its
// exit status in *status.
void setup_grade(CLI::App& app, int* status);

// Grades every answer of the file against the key and writes grades.csv (to out
// when options.out is empty) and the report; files are written whole or not at
// all. A row that cannot be used (malformed, unknown student or item, a second
// answer to the same item) is a warning on err naming its line, and grading goes
// on. Returns 0 when every row was used, 1 when some were not. Throws
// qtutor::Error for a bad key, an unreadable answers file or files that exist.
int run_grade(const GradeOptions& options, std::ostream& out, std::ostream& err);

} // namespace qtutor::cli
