// libFuzzer harness of `qtutor solve KIND OPERANDS...`: the input is the kind
// on its first line and one operand a line after it, as the shell hands them
// to the program. It goes through run_solve, the function the command calls,
// so the problem reader, every solver, the exact arithmetic and the four
// renderers are fuzzed together. qtutor::Error (and its InputError, MathError,
// OverflowError) is the expected refusal; anything else thrown, a crash, a
// hang or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_input.hpp"
#include "qtutor/cli/solve_command.hpp"
#include "qtutor/core/base/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace qtutor;
    const auto words = fuzz::lines(fuzz::as_text(data, size));
    if (words.empty()) return 0;
    cli::SolveOptions options;
    options.kind = words.front();
    options.operands.assign(words.begin() + 1, words.end());
    // The format and --rationalize follow from the input, so that every
    // renderer sees every problem without solving it four times.
    static const char* const formats[] = {"text", "md", "latex", "json"};
    options.format = formats[size % 4];
    options.rationalize = (size / 4) % 2 == 1;
    std::ostringstream out;
    try {
        if (cli::run_solve(options, out) != 0) fuzz::broken_promise();
    } catch (const InputError& e) {
        // The caret must stand inside (or just after) the operand it names.
        if (e.position() > e.input().size() || std::string(e.what()).empty()) fuzz::broken_promise();
        return 0;
    } catch (const Error& e) {
        if (std::string(e.what()).empty()) fuzz::broken_promise();
        return 0;
    }
    if (out.str().empty()) fuzz::broken_promise();
    return 0;
}
