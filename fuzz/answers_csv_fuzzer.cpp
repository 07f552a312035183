// libFuzzer harness of the answers CSV that `qtutor grade --answers` reads:
// read_csv_rows with its columns student_id,item,answer, as the grader calls
// it (a bad row is a warning and reading goes on), and once more without a
// handler of bad rows (the first one is an error). Each answer is checked
// against a fixed product, as the grader checks it. A qtutor::Error is the
// expected refusal; anything else thrown, a crash, a hang or a sanitizer
// report is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_input.hpp"
#include "qtutor/cli/csv_rows.hpp"
#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/solve/solve.hpp"

namespace {

using namespace qtutor;

// Example 5.c.1, q₁q₂ = [4, 3, 4, 7].
struct Product {
    Problem problem = read_problem(Kind::Product, {"[2,1,0,1]", "[3,1,2,1]"});
    Answer answer = solve(problem).answer;
    CheckPolicy policy = default_check_policy(Kind::Product);
};

void read_answers(const std::string& text, bool warn_on_bad_rows) {
    static const Product product;
    std::istringstream in(text);
    unsigned last_line = 0;
    // Lines only move forward, rows and warnings alike.
    auto advance = [&](unsigned line) {
        if (line < last_line) fuzz::broken_promise();
        last_line = line;
    };
    auto on_row = [&](unsigned line, cli::CsvFields<3>& fields) {
        advance(line);
        const CheckResult r = check_answer(product.problem, product.answer, fields[2], product.policy);
        if (r.score < 0 || r.score > 1 + 1e-12) fuzz::broken_promise();
    };
    auto on_bad_row = [&](unsigned line, const std::string& message) {
        advance(line);
        if (message.empty()) fuzz::broken_promise();
    };
    try {
        if (warn_on_bad_rows) {
            cli::read_csv_rows<3>(in, "answers.csv", {"student_id", "item", "answer"}, on_row, on_bad_row);
        } else {
            cli::read_csv_rows<3>(in, "answers.csv", {"student_id", "item", "answer"}, on_row);
        }
    } catch (const Error& e) {
        if (std::string(e.what()).empty()) fuzz::broken_promise();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(qtutor::fuzz::as_text(data, size));
    read_answers(text, true);
    read_answers(text, false);
    return 0;
}
