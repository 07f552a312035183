// qtutor_solve_mix: the qtutor side of the comparison with SymPy (benchmarks/sympy_baseline.py).
//
//   qtutor_solve_mix --make-mix MIX.tsv [VARIANTS]   writes a fixed, seeded exercise mix: VARIANTS
//                                                     sheets of every section, 3 exercises each
//   qtutor_solve_mix MIX.tsv ANSWERS.tsv              solves every exercise of the mix, repeatedly
//                                                     for about a second, prints the time per exercise
//                                                     and writes the answers' exact values
//
// The mix is one exercise a line: the kind and its operands as `qtutor solve KIND OPERANDS...`
// reads them, tab-separated. It is solved two ways, each timed: what `qtutor solve` computes (the
// steps and the exact answer) without rendering, and the exact answer alone (solve_answer, what
// the grader uses); the two must agree. Reading the operands is not timed.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/base/random.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/render/print/expr_printer.hpp"

namespace {

using namespace qtutor;

std::vector<std::string> split_tabs(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream in(line);
    std::string field;
    while (std::getline(in, field, '\t')) out.push_back(field);
    return out;
}

int make_mix(const std::string& path, int variants) {
    const GeneratorSpec& spec = generator_spec();
    const std::vector<std::string> sections = resolve_sections({"all"}, spec);
    std::ofstream out(path, std::ios::binary);
    int count = 0;
    for (int v = 0; v < variants; ++v) {
        const std::uint64_t seed = derive_seed(7, "bench-" + std::to_string(v));
        for (const auto& exercise : generate_exercises(sections, 3, Difficulty::Medium, spec, seed)) {
            out << kind_info(exercise.problem.kind).name;
            for (const auto& operand : solve_operands(exercise.problem)) out << '\t' << operand;
            out << '\n';
            ++count;
        }
    }
    out.close();
    if (!out) {
        std::cerr << "qtutor_solve_mix: cannot write " << path << "\n";
        return 2;
    }
    std::cout << "wrote " << count << " exercises to " << path << "\n";
    return 0;
}

// "=exact" in the ASCII notation qtutor reads, or "~decimal" for an approximate value.
std::string value_text(const Number& n) {
    if (!n.is_exact()) {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "~%.17g", n.to_double());
        return buffer;
    }
    PrintOptions options;
    options.rationalize = false;
    return "=" + print_number(n, NumberForm::Textbook, Syntax::Ascii, options);
}

double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

int run_mix(const std::string& mix_path, const std::string& answers_path) {
    std::ifstream in(mix_path, std::ios::binary);
    if (!in) {
        std::cerr << "qtutor_solve_mix: cannot read " << mix_path << "\n";
        return 2;
    }
    std::vector<Problem> problems;
    for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        std::vector<std::string> fields = split_tabs(line);
        const auto kind = kind_from_name(fields.at(0));
        if (!kind) {
            std::cerr << "qtutor_solve_mix: unknown kind " << fields[0] << "\n";
            return 2;
        }
        fields.erase(fields.begin());
        problems.push_back(read_problem(*kind, fields));
    }

    // CPU time of the process, like sympy_baseline.py: the figures hold on a loaded machine too.
    // Each way is repeated for about a second.
    const auto time_per_exercise = [&](auto&& solve_all) {
        std::size_t rounds = 0;
        const double start = cpu_seconds();
        double elapsed = 0;
        while (rounds < 3 || elapsed < 1.0) {
            solve_all();
            ++rounds;
            elapsed = cpu_seconds() - start;
        }
        return std::pair{elapsed / static_cast<double>(rounds * problems.size()), rounds};
    };
    std::vector<Solution> solutions;
    std::size_t steps = 0;
    const auto [seconds, rounds] = time_per_exercise([&] {
        solutions.clear();
        for (const auto& p : problems) solutions.push_back(solve(p));
        steps += solutions.back().steps.size();
    });
    std::vector<Answer> answers;
    const auto [answer_seconds, answer_rounds] = time_per_exercise([&] {
        answers.clear();
        for (const auto& p : problems) answers.push_back(solve_answer(p));
    });
    // The two ways must agree, or the second figure would time something else.
    for (std::size_t i = 0; i < problems.size(); ++i) {
        const auto& worked = solutions[i].answer.values;
        const auto& alone = answers[i].values;
        bool same = worked.size() == alone.size();
        for (std::size_t k = 0; same && k < worked.size(); ++k) {
            same = worked[k].is_exact() ? alone[k].is_exact() && alone[k] == worked[k]
                                        : std::fabs(alone[k].to_double() - worked[k].to_double()) < 1e-9;
        }
        if (!same) {
            std::cerr << "qtutor_solve_mix: solve_answer differs from solve on line " << i + 1 << "\n";
            return 1;
        }
    }

    std::ofstream out(answers_path, std::ios::binary);
    for (const auto& s : solutions) {
        out << kind_info(s.problem.kind).name;
        for (const auto& v : s.answer.values) out << '\t' << value_text(v);
        out << '\n';
    }
    out.close();
    if (!out) {
        std::cerr << "qtutor_solve_mix: cannot write " << answers_path << "\n";
        return 2;
    }
    std::cout << "qtutor solved " << problems.size() << " exercises " << rounds << " times: " << seconds * 1e6
              << " us CPU per exercise with the steps; " << answer_rounds << " times: " << answer_seconds * 1e6
              << " us for the answers alone (solve_answer)\n";
    std::cout << "seconds_per_exercise " << seconds << "\n";
    std::cout << "seconds_per_exercise_answers_only " << answer_seconds << "\n";
    return steps > 0 ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const std::vector<std::string> args(argv + 1, argv + argc);
        if (args.size() >= 2 && args[0] == "--make-mix") return make_mix(args[1], args.size() > 2 ? std::stoi(args[2]) : 4);
        if (args.size() == 2) return run_mix(args[0], args[1]);
        std::cerr << "usage: qtutor_solve_mix --make-mix MIX.tsv [VARIANTS] | qtutor_solve_mix MIX.tsv ANSWERS.tsv\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "qtutor_solve_mix: " << e.what() << "\n";
        return 2;
    }
}
