#include "qtutor/core/generate/exercise_generator.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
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

namespace {

// Draws one problem of the kind from `range` that is within its caps, or nothing
// after max_draw_attempts; `drew_rotation` tells whether a draw took an axis or angle.
std::optional<Problem> draw_within(Kind kind, const DifficultyRange& range, SplitMix64& rng, OperandForm form,
                                   bool* drew_rotation = nullptr) {
    if (form == OperandForm::AxisAngle && operand_forms(kind_info(kind)).size() < 2) {
        throw std::invalid_argument("draw_problem: only rotate has the axis-and-angle form");
    }
    const auto candidate_of = kind_behaviour(kind).candidate;
    generators::DrawContext draw(range, rng);
    std::optional<Problem> drawn;
    for (int attempt = 0; attempt < max_draw_attempts && !drawn; ++attempt) {
        try {
            auto candidate = candidate_of(kind, form, draw);
            if (!candidate) continue;
            // Worked out in full, as the sheet will print it: once, for both checks.
            const Solution solution = solve(*candidate);
            require_exact_answer(solution);
            // Too heavy for the level: redraw.
            if (!within_caps(exercise_size(solution), draw.range().caps)) continue;
            drawn = std::move(candidate);
        } catch (const OverflowError&) {
            // Numbers too large for exact arithmetic: not an exercise for a sheet; redraw.
        } catch (const MathError&) {
            // A degenerate case the candidate checks did not foresee; redraw.
        }
    }
    if (drew_rotation) *drew_rotation = draw.drew_rotation();
    return drawn;
}

// The level's ranges with the plan's angles and axes in place of its own: every
// rotation, including those behind unit quaternions, from exactly those.
DifficultyRange planned_range(const DifficultyRange& level, const SectionPlan& plan) {
    DifficultyRange range = level;
    if (!plan.angles.empty()) {
        for (AngleRange* angles : {&range.angles, &range.rodrigues_angles}) {
            *angles = AngleRange{plan.angles};
        }
    }
    if (!plan.axes.empty()) {
        range.axes = AxisRange{plan.axes};
        range.compose.coordinate_axes = false;
    }
    range.unit_quaternions.rotations_only = true;
    return range;
}

} // namespace

Problem draw_problem(Kind kind, Difficulty difficulty, const GeneratorSpec& spec, SplitMix64& rng, OperandForm form) {
    if (auto problem = draw_within(kind, spec.range(difficulty), rng, form)) return std::move(*problem);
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

std::vector<SectionPlan> uniform_plan(const std::vector<std::string>& section_selectors, int count_per_section,
                                      Difficulty difficulty) {
    std::vector<SectionPlan> plan;
    for (const std::string& selector : section_selectors) plan.push_back({selector, count_per_section, difficulty});
    return plan;
}

std::vector<Exercise> generate_exercises(const std::vector<SectionPlan>& plan, const GeneratorSpec& spec,
                                         std::uint64_t seed) {
    // Every selector is checked before anything is drawn.
    std::vector<SectionSelection> selections;
    std::set<std::string, std::less<>> seen;
    for (const SectionPlan& section : plan) {
        if (section.count < 1) {
            throw Error("the number of exercises per section must be at least 1, not " + std::to_string(section.count));
        }
        SectionSelection selection = parse_section_selector(section.selector, spec);
        if (!seen.insert(selection.slug).second) throw Error("section '" + selection.slug + "' is listed twice");
        selections.push_back(std::move(selection));
    }

    std::vector<Exercise> exercises;
    std::set<std::string, std::less<>> used; // canonical keys of the sheet so far
    for (std::size_t s = 0; s < plan.size(); ++s) {
        const SectionPlan& section_plan = plan[s];
        const SectionSelection& selection = selections[s];
        const SectionSpec& section = *spec.find_section(selection.slug);
        const std::string level(difficulty_name(section_plan.difficulty));
        const bool chosen = !section_plan.angles.empty() || !section_plan.axes.empty();
        const DifficultyRange& level_range = spec.range(section_plan.difficulty);
        const DifficultyRange range = chosen ? planned_range(level_range, section_plan) : level_range;
        SplitMix64 rng(derive_seed(seed, section.slug));
        bool drew_rotation = false;
        for (int index = 0; index < section_plan.count; ++index) {
            const Kind kind = selection.kinds[static_cast<std::size_t>(index) % selection.kinds.size()];
            const std::string kind_name(kind_info(kind).name);
            const KindSpec& kind_spec = *section.find_kind(kind);
            if (kind_spec.prompt_count() < 1) {
                throw std::logic_error("section " + section.slug + " has no prompt for " + kind_name);
            }
            const int prompt = static_cast<int>(rng.uniform(0, kind_spec.prompt_count() - 1));
            const OperandForm form = kind_spec.prompt_forms[static_cast<std::size_t>(prompt)];
            bool placed = false;
            for (int attempt = 0; attempt < max_repeat_attempts && !placed; ++attempt) {
                bool rotation = false;
                std::optional<Problem> problem = draw_within(kind, range, rng, form, &rotation);
                drew_rotation = drew_rotation || rotation;
                if (!problem && chosen) {
                    throw Error("section '" + section.slug + "': no " + level + " " + kind_name +
                                " exercise with the plan's angles and axes is within the level's caps; "
                                "allow other angles or axes, or a harder level");
                }
                if (!problem) {
                    throw Error("content/sections.json: the " + level + " range cannot give a non-degenerate " +
                                kind_name + " exercise");
                }
                if (!used.insert(canonical_key(*problem)).second) continue;
                exercises.push_back({section.slug + "-" + std::to_string(index + 1), section.slug,
                                     std::move(*problem), prompt, kind_spec.story});
                placed = true;
            }
            if (!placed) {
                throw Error("section '" + section.slug + "' has too few different " + level + " " + kind_name +
                            " exercises for " + std::to_string(section_plan.count) +
                            " per section; ask for fewer exercises" +
                            (chosen ? " or allow more angles or axes" : ""));
            }
        }
        if (chosen && !drew_rotation) {
            throw Error("section '" + section.slug + "' draws no rotation, so angles and axes do not apply to it");
        }
    }
    return exercises;
}

std::vector<Exercise> generate_exercises(const std::vector<std::string>& section_slugs, int count_per_section,
                                         Difficulty difficulty, const GeneratorSpec& spec, std::uint64_t seed) {
    if (count_per_section < 1) {
        throw Error("the number of exercises per section must be at least 1, not " + std::to_string(count_per_section));
    }
    return generate_exercises(uniform_plan(section_slugs, count_per_section, difficulty), spec, seed);
}

} // namespace qtutor
