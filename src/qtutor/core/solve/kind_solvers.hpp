#pragma once

#include "qtutor/core/model/problem.hpp"
#include "qtutor/core/model/solution.hpp"

// The solve layer's columns of the kind registry (core/kinds/kind_registry.cpp):
// each kind's worked solution and the same answer without steps, from a problem
// whose operands solve() and solve_answer() have checked against the kind's usage
// string. Both throw as solve() does; test_solve_answer holds them together.
namespace qtutor::solvers {

Solution parts_solution(const Problem& p);
Answer parts_answer(const Problem& p);
Solution from_parts_solution(const Problem& p);
Answer from_parts_answer(const Problem& p);
Solution norm_solution(const Problem& p);
Answer norm_answer(const Problem& p);
Solution length_solution(const Problem& p);
Answer length_answer(const Problem& p);
Solution normalize_solution(const Problem& p);
Answer normalize_answer(const Problem& p);
Solution conjugate_solution(const Problem& p);
Answer conjugate_answer(const Problem& p);
Solution inverse_solution(const Problem& p);
Answer inverse_answer(const Problem& p);
Solution dot_solution(const Problem& p);
Answer dot_answer(const Problem& p);
Solution add_solution(const Problem& p);
Answer add_answer(const Problem& p);
Solution combine_solution(const Problem& p);
Answer combine_answer(const Problem& p);
Solution product_solution(const Problem& p);
Answer product_answer(const Problem& p);
Solution rotation_solution(const Problem& p);
// The rotation quaternion of the axis and angle: the answer of rotation and exp.
Answer rotation_answer(const Problem& p);
Solution angle_solution(const Problem& p);
Answer angle_answer(const Problem& p);
Solution exp_solution(const Problem& p);
Solution vector_solution(const Problem& p);
Answer vector_answer(const Problem& p);
// Rotate by the quaternion when the problem has one, else by the axis and angle.
Solution rotate_solution(const Problem& p);
Answer rotate_answer(const Problem& p);
Solution matrix_solution(const Problem& p);
Answer matrix_answer(const Problem& p);
Solution rodrigues_solution(const Problem& p);
Answer rodrigues_answer(const Problem& p);
Solution units_solution(const Problem& p);
Answer units_answer(const Problem& p);
Solution compose_solution(const Problem& p);
// q₂q₁, the rotation quaternions of the second and the first turn.
Answer compose_answer(const Problem& p);
Solution from_matrix_solution(const Problem& p);
// The quaternion of the matrix with w ≥ 0 (Shepperd's trace method).
Answer from_matrix_answer(const Problem& p);

Solution axis_angle_solution(const Problem& p);
// v̂ and θ in [0°, 180°] of the rotation q performs (q normalized, −q when w < 0).
Answer axis_angle_answer(const Problem& p);

} // namespace qtutor::solvers
