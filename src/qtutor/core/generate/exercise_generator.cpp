#include "qtutor/core/generate/exercise_generator.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/generate/exercise_size.hpp"
#include "qtutor/core/generate/kind_generators.hpp"
#include "qtutor/core/kinds/kind_registry.hpp"
#include "qtutor/core/solve/solve.hpp"

namespace qtutor {

namespace {

// Redraws allowed for one problem that is degenerate or not nice enough. The
// nicest ranges accept about one draw in twenty; far more than that means the
// content asks for something the range cannot give.
constexpr int max_draw_attempts = 20'000;

// Redraws allowed for one exercise that repeats an earlier one of the sheet.
constexpr int max_repeat_attempts = 2'000;

// The sign of each value of the candidate's answer: a candidate that fails (numbers
// beyond Integer's digit limit, an OverflowError) is found here and redrawn instead
// of failing later.
void require_exact_answer(const Solution& solution) {
    for (const Number& value : solution.answer.values) (void)value.sign();
}

void append_key(std::string& key, const Number& n) {
    if (!n.is_exact()) {
        // The bits of the double: exact, and the same text on every machine.
        // (memcpy, not std::bit_cast: emscripten 3.1.6's libc++ lacks it.)
        const double value = n.to_double();
        std::uint64_t bits = 0;
        std::memcpy(&bits, &value, sizeof bits);
        char buffer[24];
        std::snprintf(buffer, sizeof buffer, "~%016llx", static_cast<unsigned long long>(bits));
        key += buffer;
        return;
    }
    if (n.exact().is_zero()) {
        key += '0';
        return;
    }
    bool first = true;
    for (const SurdTerm& term : n.exact().terms()) {
        if (!first) key += '+';
        first = false;
        key += term.coefficient.num().to_string();
        if (!term.coefficient.is_integer()) {
            key += '/';
            key += term.coefficient.den().to_string();
        }
        if (term.radicand != 1) {
            key += 'r';
            key += term.radicand.to_string();
        }
    }
}

void append_key(std::string& key, const Vec3& v) {
    key += '(';
    for (const Number& c : v.components()) {
        append_key(key, c);
        key += ',';
    }
    key += ')';
}

void append_key(std::string& key, const Quaternion& q) {
    key += '[';
    for (const Number& c : q.components()) {
        append_key(key, c);
        key += ',';
    }
    key += ']';
}

} // namespace

Problem draw_problem(Kind kind, Difficulty difficulty, const GeneratorSpec& spec, SplitMix64& rng, OperandForm form) {
    if (form == OperandForm::AxisAngle && operand_forms(kind_info(kind)).size() < 2) {
        throw std::invalid_argument("draw_problem: only rotate has the axis-and-angle form");
    }
    const auto candidate_of = kind_behaviour(kind).candidate;
    generators::DrawContext draw(spec.range(difficulty), rng);
    for (int attempt = 0; attempt < max_draw_attempts; ++attempt) {
        try {
            auto candidate = candidate_of(kind, form, draw);
            if (!candidate) continue;
            // Worked out in full, as the sheet will print it: once, for both checks.
            const Solution solution = solve(*candidate);
            require_exact_answer(solution);
            // Too heavy for the level: redraw.
            if (!within_caps(exercise_size(solution), draw.range().caps)) continue;
            return std::move(*candidate);
        } catch (const OverflowError&) {
            // Numbers too large for exact arithmetic: not an exercise for a sheet; redraw.
        } catch (const MathError&) {
            // A degenerate case the candidate checks did not foresee; redraw.
        }
    }
    throw Error("content/sections.json: the " + std::string(difficulty_name(difficulty)) +
                " range cannot give a non-degenerate " + std::string(kind_info(kind).name) + " exercise");
}

std::string canonical_key(const Problem& problem) {
    std::string key(kind_info(problem.kind).name);
    key += " q";
    for (const Quaternion& q : problem.quaternions) append_key(key, q);
    key += " s";
    for (const Number& s : problem.scalars) {
        append_key(key, s);
        key += ',';
    }
    if (problem.axis) {
        key += " axis";
        append_key(key, *problem.axis);
    }
    if (problem.angle) {
        key += " angle";
        append_key(key, problem.angle->degrees);
    }
    if (problem.vector) {
        key += " v";
        append_key(key, *problem.vector);
    }
    // Only compose, units and from-matrix fill these: the keys of the other kinds are as they were.
    if (!problem.units.empty()) {
        key += " u";
        for (const Quaternion& u : problem.units) append_key(key, u);
    }
    if (problem.axis2) {
        key += " axis2";
        append_key(key, *problem.axis2);
    }
    if (problem.angle2) {
        key += " angle2";
        append_key(key, problem.angle2->degrees);
    }
    if (problem.matrix) {
        key += " m";
        for (const auto& row : problem.matrix->rows) append_key(key, Vec3{row[0], row[1], row[2]});
    }
    return key;
}

std::vector<Exercise> generate_exercises(const std::vector<std::string>& section_slugs, int count_per_section,
                                         Difficulty difficulty, const GeneratorSpec& spec, std::uint64_t seed) {
    if (count_per_section < 1) {
        throw Error("the number of exercises per section must be at least 1, not " + std::to_string(count_per_section));
    }
    // Every selector is checked before anything is drawn.
    std::vector<SectionSelection> selections;
    std::set<std::string, std::less<>> seen;
    for (const std::string& selector : section_slugs) {
        SectionSelection selection = parse_section_selector(selector, spec);
        if (!seen.insert(selection.slug).second) throw Error("section '" + selection.slug + "' is listed twice");
        selections.push_back(std::move(selection));
    }

    std::vector<Exercise> exercises;
    std::set<std::string, std::less<>> used; // canonical keys of the sheet so far
    for (const SectionSelection& selection : selections) {
        const SectionSpec& section = *spec.find_section(selection.slug);
        SplitMix64 rng(derive_seed(seed, section.slug));
        for (int index = 0; index < count_per_section; ++index) {
            const Kind kind = selection.kinds[static_cast<std::size_t>(index) % selection.kinds.size()];
            const KindSpec& kind_spec = *section.find_kind(kind);
            if (kind_spec.prompt_count() < 1) {
                throw std::logic_error("section " + section.slug + " has no prompt for " +
                                       std::string(kind_info(kind).name));
            }
            const int prompt = static_cast<int>(rng.uniform(0, kind_spec.prompt_count() - 1));
            const OperandForm form = kind_spec.prompt_forms[static_cast<std::size_t>(prompt)];
            bool placed = false;
            for (int attempt = 0; attempt < max_repeat_attempts && !placed; ++attempt) {
                Problem problem = draw_problem(kind, difficulty, spec, rng, form);
                if (!used.insert(canonical_key(problem)).second) continue;
                exercises.push_back(
                    {section.slug + "-" + std::to_string(index + 1), section.slug, std::move(problem), prompt});
                placed = true;
            }
            if (!placed) {
                throw Error("section '" + section.slug + "' has too few different " +
                            std::string(difficulty_name(difficulty)) + " " + std::string(kind_info(kind).name) +
                            " exercises for " + std::to_string(count_per_section) +
                            " per section; ask for fewer exercises");
            }
        }
    }
    return exercises;
}

} // namespace qtutor
