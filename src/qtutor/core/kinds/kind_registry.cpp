#include "qtutor/core/kinds/kind_registry.hpp"

#include <array>
#include <stdexcept>

#include "qtutor/core/check/kind_mistakes.hpp"
#include "qtutor/core/generate/kind_generators.hpp"
#include "qtutor/core/solve/kind_solvers.hpp"

namespace qtutor {

namespace {

using namespace solvers;
using namespace mistakes;
using namespace generators;

// kind, solution, answer, mistakes, candidate.
constexpr std::array<KindBehaviour, kind_count> behaviours{{
    {Kind::Parts, parts_solution, parts_answer, parts_mistakes, parts_candidate},
    {Kind::FromParts, from_parts_solution, from_parts_answer, from_parts_mistakes, from_parts_candidate},
    {Kind::Norm, norm_solution, norm_answer, norm_mistakes, norm_candidate},
    {Kind::Length, length_solution, length_answer, length_mistakes, perfect_square_candidate},
    {Kind::Normalize, normalize_solution, normalize_answer, normalize_mistakes, perfect_square_candidate},
    {Kind::Conjugate, conjugate_solution, conjugate_answer, conjugate_mistakes, conjugate_candidate},
    {Kind::Inverse, inverse_solution, inverse_answer, inverse_mistakes, perfect_square_candidate},
    {Kind::Dot, dot_solution, dot_answer, dot_mistakes, two_quaternions_candidate},
    {Kind::Add, add_solution, add_answer, add_mistakes, two_quaternions_candidate},
    {Kind::Combine, combine_solution, combine_answer, combine_mistakes, combine_candidate},
    {Kind::Product, product_solution, product_answer, product_mistakes, product_candidate},
    {Kind::Rotation, rotation_solution, rotation_answer, rotation_mistakes, rotation_candidate},
    {Kind::Angle, angle_solution, angle_answer, angle_mistakes, angle_candidate},
    {Kind::Exp, exp_solution, rotation_answer, exp_mistakes, rotation_candidate},
    {Kind::Vector, vector_solution, vector_answer, vector_mistakes, vector_candidate},
    {Kind::Rotate, rotate_solution, rotate_answer, rotate_mistakes, rotate_candidate},
    {Kind::Matrix, matrix_solution, matrix_answer, matrix_mistakes, matrix_candidate},
    {Kind::Rodrigues, rodrigues_solution, rodrigues_answer, rodrigues_mistakes, rodrigues_candidate},
    {Kind::Units, units_solution, units_answer, units_mistakes, units_candidate},
    {Kind::Compose, compose_solution, compose_answer, compose_mistakes, compose_candidate},
    {Kind::FromMatrix, from_matrix_solution, from_matrix_answer, from_matrix_mistakes, from_matrix_candidate},
    {Kind::AxisAngle, axis_angle_solution, axis_angle_answer, axis_angle_mistakes, axis_angle_candidate},
}};

// Row i is Kind i, and no row lacks a function.
constexpr bool complete() {
    for (std::size_t i = 0; i < behaviours.size(); ++i) {
        const KindBehaviour& row = behaviours[i];
        if (row.kind != static_cast<Kind>(i)) return false;
        if (!row.solution || !row.answer || !row.mistakes || !row.candidate) return false;
    }
    return true;
}
#ifndef QTUTOR_NULL_SANITIZER // see CMakeLists.txt
static_assert(complete(), "kind registry: one complete row per Kind, in Kind order");
#endif

} // namespace

std::span<const KindBehaviour> all_kind_behaviours() { return behaviours; }

const KindBehaviour& kind_behaviour(Kind kind) {
    const auto i = static_cast<std::size_t>(kind);
    if (i >= behaviours.size()) throw std::logic_error("kind_behaviour: unknown kind");
    return behaviours[i];
}

} // namespace qtutor
