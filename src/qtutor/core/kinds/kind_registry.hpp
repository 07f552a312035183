#pragma once

// The behaviour of every kind, one row per kind in Kind order: how core solves it
// step by step, answers it without steps, names its common mistakes and draws it
// for a sheet. Its traits (name, usage, answer shape, whether −q is the same
// answer, picture, ...) are the rows of model/kind.cpp.
//
// Why one table (ninja's kTools) and not one folder per kind (Numbas' part types):
// the functions of a row belong to different concerns (solve/, check/, generate/),
// each with helpers its kinds share (the rotation steps serve rotation, rotate and
// exp; the mistakes share a Collector; the candidates share the draws), so they stay
// in their concern's files as named free functions, and this table is the one place
// that says which function does what for which kind. A kind is added by one row here
// and one in model/kind.cpp; a row missing, out of order or missing a function does
// not compile (static_assert in kind_registry.cpp).
//
// What a picture turns is not a column: render/picture draws it from the kind's
// Picture trait, the problem's operands and the answer's shape, with no code per kind.

#include <optional>
#include <span>

#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/model/problem.hpp"
#include "qtutor/core/model/solution.hpp"

namespace qtutor {

namespace generators {
class DrawContext;
}
namespace mistakes {
class Collector;
}

// The worked solution, for solve(); the problem has the operands of its usage string.
using SolutionOf = Solution (*)(const Problem&);
// The same answer without steps (no display), for solve_answer(); operands as above.
using AnswerOf = Answer (*)(const Problem&);
// Adds the answers of the kind's common mistakes, for common_mistakes().
using MistakesOf = void (*)(mistakes::Collector&, const Problem&);
// A drawn problem of the kind in an operand form, or nothing to redraw, for draw_problem().
using CandidateOf = std::optional<Problem> (*)(Kind, OperandForm, generators::DrawContext&);

struct KindBehaviour {
    Kind kind;
    SolutionOf solution;
    AnswerOf answer;
    MistakesOf mistakes;
    CandidateOf candidate;
};

// Every row, in Kind order.
std::span<const KindBehaviour> all_kind_behaviours();
// The row of `kind`. Throws std::logic_error for a value that is no Kind.
const KindBehaviour& kind_behaviour(Kind kind);

} // namespace qtutor
