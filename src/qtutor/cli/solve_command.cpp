#include "qtutor/cli/solve_command.hpp"

#include <algorithm>
#include <memory>

#include <fmt/format.h>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/solution/solution_renderer.hpp"

namespace qtutor::cli {

std::string shell_quoted_operands(std::string_view operands) {
    // Brackets, parentheses and < > mean something to the shell: quote them.
    std::string out;
    std::size_t start = 0;
    while (start < operands.size()) {
        const std::size_t end = std::min(operands.find(' ', start), operands.size());
        const std::string_view word = operands.substr(start, end - start);
        if (!out.empty()) out += ' ';
        const bool plain = word.find_first_of("[]()<>*|&;") == std::string_view::npos;
        out += plain ? std::string(word) : fmt::format("\"{}\"", word);
        start = end + 1;
    }
    return out;
}

std::string kinds_help() {
    std::string text = "Kinds (chapter section, operands, what it computes, an example):\n";
    for (const auto& info : all_kinds()) {
        text += fmt::format("  {:<11} {:<4} {:<28} {}\n  {:<16} qtutor solve {} {}\n", info.name, info.section,
                            info.usage, info.summary, "", info.name, shell_quoted_operands(info.example));
    }
    text += "Quaternions: [a,b,c,d], a+bi+cj+dk or [a,(x,y,z)]; vectors: (x,y,z) or <x,y,z>;\n"
            "numbers: 3, -1/3, 0.25, sqrt(2)/2, 2√3; angles: 90 (degrees), 90deg, pi/2, 1.2rad.";
    return text;
}

void setup_solve(CLI::App& app, int* status) {
    auto options = std::make_shared<SolveOptions>();
    CLI::App* solve = app.add_subcommand("solve", "Solve a problem of the chapter step by step");
    solve->add_option("KIND", options->kind, "What to compute (see the list below), followed by its OPERANDS")->required();
    solve->add_option("-f,--format", options->format, "Output format")
        ->check(CLI::IsMember({"text", "md", "latex", "json"}))
        ->capture_default_str();
    solve->add_flag("--rationalize", options->rationalize, "Write 1/√7 as √7/7 (no roots in denominators)");
    solve->add_flag("--fractions", options->fractions,
                    "Exact fractions and roots even when an operand is a decimal (by default decimals in, decimals out)");
    solve->footer(kinds_help());
    // Operands are taken as they are, not as CLI11 positionals: CLI11 would
    // split "[2,1,0,1]" at its commas, and "-2" or "-k" must stay numbers.
    solve->allow_extras();
    solve->callback([solve, options, status] {
        options->operands = solve->remaining();
        *status = run_solve(*options, std::cout);
    });
}

int run_solve(const SolveOptions& options, std::ostream& out) {
    const auto kind = kind_from_name(options.kind);
    if (!kind) throw Error(fmt::format("unknown kind '{}' (qtutor solve --help lists them)", options.kind));
    for (const auto& operand : options.operands) {
        if (operand.starts_with("--")) throw Error(fmt::format("unknown option '{}' (qtutor solve --help)", operand));
    }
    const Solution solution = solve(read_problem(*kind, options.operands));

    const PrintOptions print_options = solve_print_options(solution, options.rationalize, options.fractions);
    if (options.format == "json") {
        out << solution_json(solution, print_options).dump(2) << '\n';
    } else if (options.format == "md") {
        out << render_markdown(solution, print_options);
    } else if (options.format == "latex") {
        out << render_latex_document(solution, print_options);
    } else {
        out << render_text(solution, print_options);
    }
    return 0;
}

} // namespace qtutor::cli
