#include "qtutor/core/solve/solve.hpp"

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/kinds/kind_registry.hpp"
#include "qtutor/core/model/kind.hpp"

namespace qtutor {

namespace {

// The operands one form of a usage string names, by the Problem field they fill.
struct Needs {
    std::size_t quaternions = 0;
    std::size_t scalars = 0;
    bool vector = false;
    bool axis = false;
    bool angle = false;
    bool units = false;
    bool axis2 = false;
    bool angle2 = false;
    bool matrix = false;
};

Needs form_needs(const std::vector<std::string_view>& form) {
    Needs needs;
    for (const auto name : form) {
        switch (operand_named(name).field) {
        case OperandField::Quaternions: ++needs.quaternions; break;
        case OperandField::Scalars: ++needs.scalars; break;
        case OperandField::Vector: needs.vector = true; break;
        case OperandField::Axis: needs.axis = true; break;
        case OperandField::Angle: needs.angle = true; break;
        case OperandField::Units: needs.units = true; break;
        case OperandField::Axis2: needs.axis2 = true; break;
        case OperandField::Angle2: needs.angle2 = true; break;
        case OperandField::Matrix: needs.matrix = true; break;
        }
    }
    return needs;
}

// What a needs and b does not.
Needs minus(const Needs& a, const Needs& b) {
    return {a.quaternions != b.quaternions ? a.quaternions : 0, a.scalars != b.scalars ? a.scalars : 0,
            a.vector && !b.vector, a.axis && !b.axis, a.angle && !b.angle, a.units && !b.units,
            a.axis2 && !b.axis2, a.angle2 && !b.angle2, a.matrix && !b.matrix};
}

// What a and b both need.
Needs common(const Needs& a, const Needs& b) {
    return {a.quaternions == b.quaternions ? a.quaternions : 0, a.scalars == b.scalars ? a.scalars : 0,
            a.vector && b.vector, a.axis && b.axis, a.angle && b.angle, a.units && b.units,
            a.axis2 && b.axis2, a.angle2 && b.angle2, a.matrix && b.matrix};
}

std::string kind_name(const Problem& p) { return std::string(kind_info(p.kind).name); }

std::string count_of(std::size_t n, const std::string& what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

// Throws MathError, naming the first operand missing, unless p has what `needs` says:
// the numbers, the quaternions, the vector, the axis and the angle, in that order.
void require(const Problem& p, const Needs& needs) {
    if (needs.scalars > 0 && p.scalars.size() != needs.scalars) {
        throw MathError(kind_name(p) + " needs " + count_of(needs.scalars, "number") + ", got " +
                        std::to_string(p.scalars.size()));
    }
    if (needs.quaternions > 0 && p.quaternions.size() != needs.quaternions) {
        throw MathError(kind_name(p) + " needs " + count_of(needs.quaternions, "quaternion") + ", got " +
                        std::to_string(p.quaternions.size()));
    }
    if (needs.vector && !p.vector) throw MathError(kind_name(p) + " needs a vector");
    if (needs.axis && !p.axis) throw MathError(kind_name(p) + " needs a rotation axis");
    if (needs.angle && !p.angle) throw MathError(kind_name(p) + " needs an angle");
    if (needs.units && p.units.empty()) throw MathError(kind_name(p) + " needs a product of units");
    if (needs.axis2 && !p.axis2) throw MathError(kind_name(p) + " needs a second rotation axis");
    if (needs.angle2 && !p.angle2) throw MathError(kind_name(p) + " needs a second angle");
    if (needs.matrix && !p.matrix) throw MathError(kind_name(p) + " needs a matrix");
}

// Whether p has any of the operands `needs` names.
bool has_any(const Problem& p, const Needs& needs) {
    return (needs.quaternions > 0 && !p.quaternions.empty()) || (needs.scalars > 0 && !p.scalars.empty()) ||
           (needs.vector && p.vector) || (needs.axis && p.axis) || (needs.angle && p.angle) ||
           (needs.units && !p.units.empty()) || (needs.axis2 && p.axis2) || (needs.angle2 && p.angle2) ||
           (needs.matrix && p.matrix);
}

// "a quaternion", "an axis and an angle".
std::string described(const Needs& needs) {
    std::vector<std::string> parts;
    if (needs.scalars > 0) parts.push_back(needs.scalars == 1 ? "a number" : count_of(needs.scalars, "number"));
    if (needs.quaternions > 0) {
        parts.push_back(needs.quaternions == 1 ? "a quaternion" : count_of(needs.quaternions, "quaternion"));
    }
    if (needs.vector) parts.emplace_back("a vector");
    if (needs.axis) parts.emplace_back("an axis");
    if (needs.angle) parts.emplace_back("an angle");
    if (needs.units) parts.emplace_back("a product of units");
    if (needs.axis2) parts.emplace_back("a second axis");
    if (needs.angle2) parts.emplace_back("a second angle");
    if (needs.matrix) parts.emplace_back("a matrix");
    std::string text;
    for (const auto& part : parts) text += (text.empty() ? "" : " and ") + part;
    return text;
}

// What a kind's usage string asks for: of a kind of two forms (rotate: Q VECTOR |
// AXIS ANGLE VECTOR) what both forms name, then what only the first and only the second does.
struct KindNeeds {
    Needs both;
    std::optional<std::pair<Needs, Needs>> only;
};

KindNeeds kind_needs(const KindInfo& info) {
    const auto forms = operand_forms(info);
    if (forms.size() == 1) return {form_needs(forms[0]), std::nullopt};
    if (forms.size() != 2) throw std::logic_error("solve: a usage string of more than two forms");
    const Needs first = form_needs(forms[0]);
    const Needs second = form_needs(forms[1]);
    return {common(first, second), std::pair{minus(first, second), minus(second, first)}};
}

// Read from the usage strings once.
const KindNeeds& needs_of(Kind kind) {
    static const auto table = [] {
        std::array<KindNeeds, kind_count> needs{};
        for (const KindInfo& info : all_kinds()) needs[static_cast<std::size_t>(info.kind)] = kind_needs(info);
        return needs;
    }();
    (void)kind_info(kind); // throws for a value that is no Kind
    return table[static_cast<std::size_t>(kind)];
}

// Throws MathError unless the problem has the operands of its kind's usage string:
// of a kind of two forms, what both name and the rest of exactly one of them.
void require_operands(const Problem& p) {
    const KindNeeds& needs = needs_of(p.kind);
    require(p, needs.both);
    if (!needs.only) return;
    const auto& [only_first, only_second] = *needs.only;
    const bool has_first = has_any(p, only_first);
    const bool has_second = has_any(p, only_second);
    if (has_first && has_second) {
        throw MathError(kind_name(p) + " takes either " + described(only_first) + " or " + described(only_second) +
                        ", not both");
    }
    if (!has_first && !has_second) {
        throw MathError(kind_name(p) + " needs " + described(only_first) + ", or " + described(only_second));
    }
    require(p, has_first ? only_first : only_second);
}

} // namespace

Solution solve(const Problem& problem) {
    require_operands(problem);
    Solution solution = kind_behaviour(problem.kind).solution(problem);
    solution.problem = problem;
    return solution;
}

Answer solve_answer(const Problem& problem) {
    require_operands(problem);
    return kind_behaviour(problem.kind).answer(problem);
}

} // namespace qtutor
