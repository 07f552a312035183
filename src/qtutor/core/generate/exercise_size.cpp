#include "qtutor/core/generate/exercise_size.hpp"

#include <algorithm>
#include <limits>

namespace qtutor {

namespace {

std::int64_t capped(const Integer& n) {
    const auto value = n.to_int64();
    if (!value) return std::numeric_limits<std::int64_t>::max();
    return *value < 0 ? (*value == std::numeric_limits<std::int64_t>::min() ? std::numeric_limits<std::int64_t>::max() : -*value)
                      : *value;
}

struct Largest {
    std::int64_t radicand = 1;
    std::int64_t denominator = 1;

    void add(const Number& number) {
        if (!number.is_exact()) return;
        for (const SurdTerm& term : number.exact().terms()) {
            radicand = std::max(radicand, capped(term.radicand));
            denominator = std::max(denominator, capped(term.coefficient.den()));
        }
    }
};

void measure(const Expr& expr, Largest& largest) {
    if (!expr) return;
    const ExprNode& node = expr.node();
    if (node.kind == ExprKind::Number) largest.add(node.number);
    if (node.kind == ExprKind::Sqrt && !node.children.empty() && node.children[0]->kind == ExprKind::Number) {
        const Number& inside = node.children[0]->number;
        if (inside.is_exact() && inside.exact().is_rational()) {
            const Rational r = inside.exact().rational();
            largest.radicand = std::max({largest.radicand, capped(r.num()), capped(r.den())});
        }
    }
    for (const Expr& child : node.children) measure(child, largest);
}

void measure(const std::vector<Step>& steps, Largest& largest, int& lines) {
    for (const Step& step : steps) {
        ++lines;
        measure(step.math, largest);
        measure(step.substeps, largest, lines);
    }
}

} // namespace

ExerciseSize exercise_size(const Solution& solution) {
    ExerciseSize size;
    Largest answer;
    Largest mixed;
    for (const Number& value : solution.answer.values) {
        answer.add(value);
        if (!value.is_exact()) continue;
        const auto& terms = value.exact().terms();
        const int surds = static_cast<int>(std::count_if(terms.begin(), terms.end(),
                                                         [](const SurdTerm& t) { return !t.radicand.is_one(); }));
        size.answer_surds = std::max(size.answer_surds, surds);
        if (surds >= 2) mixed.add(value);
    }
    size.mixed_radicand = mixed.radicand;
    size.mixed_denominator = mixed.denominator;
    size.answer_radicand = answer.radicand;
    size.answer_denominator = answer.denominator;
    Largest steps;
    measure(solution.steps, steps, size.step_lines);
    size.step_radicand = steps.radicand;
    size.step_denominator = steps.denominator;
    return size;
}

bool within_caps(const ExerciseSize& size, const LevelCaps& caps) {
    return size.answer_surds <= caps.surds && size.answer_radicand <= caps.radicand &&
           size.answer_denominator <= caps.denominator && size.mixed_radicand <= caps.mixed_radicand &&
           size.mixed_denominator <= caps.mixed_denominator && size.step_radicand <= caps.step_radicand &&
           size.step_denominator <= caps.step_denominator;
}

} // namespace qtutor
