// Google Benchmark of qtutor's hot paths: exact arithmetic, each solver with its steps, the
// printers and renderers, the sheet documents, the JSON key and the whole sheet job, the
// answer reader and checker.
// Built with -DQTUTOR_BENCHMARKS=ON; scripts/bench runs it with the other figures.
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/input/answer_reader.hpp"
#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/generate/solved_exercises.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/base/random.hpp"
#include "qtutor/core/math/rational.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "qtutor/render/solution/json_renderer.hpp"
#include "qtutor/render/solution/latex_renderer.hpp"
#include "qtutor/render/solution/markdown_renderer.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"
#include "qtutor/render/sheet/sheet_job.hpp"
#include "qtutor/render/sheet/sheet_sink.hpp"
#include "qtutor/render/sheet/template_set.hpp"
#include "qtutor/render/solution/text_renderer.hpp"

namespace {

using namespace qtutor;

// The problem of `qtutor solve KIND` with the kind's --help example.
Problem example_problem(Kind kind) {
    std::vector<std::string> operands;
    std::istringstream in{std::string(kind_info(kind).example)};
    for (std::string word; in >> word;) operands.push_back(word);
    return read_problem(kind, operands);
}

// ---- exact arithmetic ----

void BM_RationalArithmetic(benchmark::State& state) {
    const Rational a(355, 113);
    const Rational b(-22, 7);
    for (auto _ : state) {
        Rational r = (a + b) * (a - b) / (b * b);
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_RationalArithmetic);

void BM_ExactSurdArithmetic(benchmark::State& state) {
    // (√6 + √2)/4 · (√6 − √2)/4 and the like: what rotations by multiples of 15° compute.
    const Exact c = (Exact::sqrt_of(6) + Exact::sqrt_of(2)) / Exact(4);
    const Exact s = (Exact::sqrt_of(6) - Exact::sqrt_of(2)) / Exact(4);
    const Exact axis = Exact::sqrt_of(Rational(3, 17));
    for (auto _ : state) {
        Exact r = c * c + s * s * axis - c * s / axis;
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_ExactSurdArithmetic);

void BM_ExactSqrt(benchmark::State& state) {
    std::int64_t n = 1;
    for (auto _ : state) {
        Exact r = Exact::sqrt_of(n * 7919 % 1000003);
        benchmark::DoNotOptimize(r);
        ++n;
    }
}
BENCHMARK(BM_ExactSqrt);

// ---- solvers, steps included ----

void BM_Solve(benchmark::State& state, Kind kind) {
    const Problem problem = example_problem(kind);
    for (auto _ : state) {
        Solution s = solve(problem);
        benchmark::DoNotOptimize(s);
    }
}

// The answer alone, as the grader and the key's verification compute it.
void BM_SolveAnswer(benchmark::State& state, Kind kind) {
    const Problem problem = example_problem(kind);
    for (auto _ : state) {
        Answer a = solve_answer(problem);
        benchmark::DoNotOptimize(a);
    }
}

void register_solvers() {
    for (const KindInfo& info : all_kinds()) {
        benchmark::RegisterBenchmark(("BM_Solve/" + std::string(info.name)).c_str(), BM_Solve, info.kind);
    }
    for (const KindInfo& info : all_kinds()) {
        benchmark::RegisterBenchmark(("BM_SolveAnswer/" + std::string(info.name)).c_str(), BM_SolveAnswer, info.kind);
    }
}

// ---- printers and renderers (the product of Example 5.c.1, the richest steps) ----

const Solution& product_solution() {
    static const Solution s = solve(example_problem(Kind::Product));
    return s;
}

void print_all_steps(const std::vector<Step>& steps, Syntax syntax, std::size_t& bytes) {
    for (const auto& step : steps) {
        if (step.math) bytes += print(step.math, syntax).size();
        print_all_steps(step.substeps, syntax, bytes);
    }
}

void BM_PrintSteps(benchmark::State& state, Syntax syntax) {
    const Solution& s = product_solution();
    std::size_t bytes = 0;
    for (auto _ : state) print_all_steps(s.steps, syntax, bytes);
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK_CAPTURE(BM_PrintSteps, unicode, Syntax::Unicode);
BENCHMARK_CAPTURE(BM_PrintSteps, latex, Syntax::Latex);
BENCHMARK_CAPTURE(BM_PrintSteps, ascii, Syntax::Ascii);

void BM_RenderText(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(render_text(product_solution()));
}
BENCHMARK(BM_RenderText);

void BM_RenderMarkdown(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(render_markdown(product_solution()));
}
BENCHMARK(BM_RenderMarkdown);

void BM_RenderLatex(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(render_latex_document(product_solution()));
}
BENCHMARK(BM_RenderLatex);

void BM_RenderJson(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(solution_json(product_solution()).dump());
}
BENCHMARK(BM_RenderJson);

// ---- a student's sheet: 16 exercises as in scripts/bench's roster run ----

const std::vector<std::string>& bench_sections() {
    static const std::vector<std::string> sections = resolve_sections(
        {"product", "rotate", "matrix", "inverse", "norm", "dot", "conjugate", "exp"}, generator_spec());
    return sections;
}

const SheetVariant& bench_variant() {
    static const SheetVariant variant = [] {
        const std::uint64_t seed = derive_seed(1, "s0001");
        return SheetVariant{Student{"s0001", "Ana García"}, seed,
                            solved_exercises(bench_sections(), 2, Difficulty::Medium, generator_spec(), seed)};
    }();
    return variant;
}

void BM_GenerateAndSolve16(benchmark::State& state) {
    const GeneratorSpec& spec = generator_spec();
    std::uint64_t n = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(
            solved_exercises(bench_sections(), 2, Difficulty::Medium, spec, derive_seed(1, std::to_string(++n))));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 16);
}
BENCHMARK(BM_GenerateAndSolve16);

void BM_SheetDocument(benchmark::State& state, bool answer_key, DocumentFormat format) {
    const TemplateSet templates = TemplateSet::built_in();
    const SheetHeader header{"Homework 7", "", "", "", 1};
    for (auto _ : state) {
        benchmark::DoNotOptimize(answer_key ? render_answer_key(header, bench_variant(), format, templates)
                                            : render_worksheet(header, bench_variant(), format, templates));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 16);
}
BENCHMARK_CAPTURE(BM_SheetDocument, worksheet_md, false, DocumentFormat::Markdown);
BENCHMARK_CAPTURE(BM_SheetDocument, answer_key_md, true, DocumentFormat::Markdown);
BENCHMARK_CAPTURE(BM_SheetDocument, worksheet_tex, false, DocumentFormat::Latex);
BENCHMARK_CAPTURE(BM_SheetDocument, answer_key_tex, true, DocumentFormat::Latex);

void BM_AnswerKeyJson(benchmark::State& state) {
    const SheetInfo info{SheetHeader{"Homework 7", "", "", ""}, 1, "medium", {"product"}, 2, {}};
    std::size_t bytes = 0;
    for (auto _ : state) {
        std::ostringstream out;
        AnswerKeyWriter writer(out, info);
        writer.add(bench_variant());
        writer.finish();
        bytes += out.str().size();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 16);
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_AnswerKeyJson);

// The whole sheet job for that student in md, tex and json, the files kept in memory.
void BM_SheetJob(benchmark::State& state, SheetThreads threads) {
    SheetJobOptions options;
    options.sections = bench_sections();
    options.header = SheetHeader{"Homework 7", "", "", ""};
    options.threads = threads;
    const std::vector<Student> roster{{"s0001", "Ana García"}};
    for (auto _ : state) {
        MemorySheetSink sink;
        benchmark::DoNotOptimize(run_sheet_job(roster, options, sink));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 16);
}
BENCHMARK_CAPTURE(BM_SheetJob, parallel, SheetThreads::parallel)->UseRealTime();
BENCHMARK_CAPTURE(BM_SheetJob, sequential, SheetThreads::sequential)->UseRealTime();

// ---- the answer reader and checker ----

void BM_ReadAnswer(benchmark::State& state, std::string text, AnswerShape shape) {
    for (auto _ : state) benchmark::DoNotOptimize(read_answer(text, shape));
}
BENCHMARK_CAPTURE(BM_ReadAnswer, quaternion, std::string("[-38, 58, -113, -69]"), AnswerShape::Quaternion);
BENCHMARK_CAPTURE(BM_ReadAnswer, hamilton_form, std::string("7 + 67i - 27j - 23k"), AnswerShape::Quaternion);
BENCHMARK_CAPTURE(BM_ReadAnswer, surds, std::string("[sqrt(6)/4 + sqrt(2)/4, 0, (1 - √3)/4, \\frac{\\sqrt{3}-1}{4}]"),
                  AnswerShape::Quaternion);
BENCHMARK_CAPTURE(BM_ReadAnswer, decimals, std::string("[0.866, 0.267, 0.134, -0.401]"), AnswerShape::Quaternion);
BENCHMARK_CAPTURE(BM_ReadAnswer, matrix,
                  std::string("[[1/3, -2/3, 2/3], [2/3, -1/3, -2/3], [2/3, 2/3, 1/3]]"), AnswerShape::Matrix);

void BM_CheckAnswer(benchmark::State& state, std::string text) {
    const Solution& s = product_solution();
    const CheckPolicy policy = default_check_policy(Kind::Product);
    for (auto _ : state) benchmark::DoNotOptimize(check_answer(s, text, policy)); // as qtutor grade does
}
BENCHMARK_CAPTURE(BM_CheckAnswer, correct, std::string("[4, 3, 4, 7]"));
BENCHMARK_CAPTURE(BM_CheckAnswer, wrong_order, std::string("[4, 1, 0, 3]"));
BENCHMARK_CAPTURE(BM_CheckAnswer, wrong, std::string("[5, 3, 4, 7]"));
BENCHMARK_CAPTURE(BM_CheckAnswer, unreadable, std::string("[4, 3, 4"));

} // namespace

int main(int argc, char** argv) {
    register_solvers();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
