#include "qtutor/core/solve/from_matrix.hpp"

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/literals.hpp"
#include "qtutor/core/solve/names.hpp"

namespace qtutor::solvers {

namespace {

// R₃₂, the entry of row 3 and column 2 (counted from 1, as the chapter does).
Expr entry_name(int row, int col) { return names::scalar("R", std::to_string(row) + std::to_string(col)); }
const Number& entry(const Matrix3& r, int row, int col) { return r.at(row - 1, col - 1); }

// The component names in quaternion order.
Expr component_name(int c) { return names::scalar(std::string(1, "wxyz"[c])); }

// 1 ± R₁₁ ± R₂₂ ± R₃₃ of the branch, as names and as numbers: + for the branch's own
// diagonal entry (all + for w).
std::array<int, 3> diagonal_signs(int branch) {
    return {branch == 0 || branch == 1 ? 1 : -1, branch == 0 || branch == 2 ? 1 : -1, branch == 0 || branch == 3 ? 1 : -1};
}

Expr signed_sum(const std::array<Expr, 3>& terms, const std::array<int, 3>& signs) {
    std::vector<Expr> items{ex::num(1)};
    for (std::size_t i = 0; i < 3; ++i) items.push_back(signs[i] < 0 ? ex::neg(terms[i]) : terms[i]);
    return ex::sum(std::move(items));
}

// Which entries give 4·(root component)·(component c): a difference for pairs with w,
// a sum for the others. {row, col} of the first and second entry, and whether they add.
struct Pair {
    int r1, c1, r2, c2;
    bool plus;
};
Pair pair_of(int a, int b) {
    if (a > b) std::swap(a, b);
    // (w,x) (w,y) (w,z) (x,y) (x,z) (y,z)
    if (a == 0 && b == 1) return {3, 2, 2, 3, false};
    if (a == 0 && b == 2) return {1, 3, 3, 1, false};
    if (a == 0 && b == 3) return {2, 1, 1, 2, false};
    if (a == 1 && b == 2) return {1, 2, 2, 1, true};
    if (a == 1 && b == 3) return {1, 3, 3, 1, true};
    return {2, 3, 3, 2, true};
}

} // namespace

void require_rotation_matrix(const Matrix3& r) {
    if (!(transpose(r) * r == Matrix3::identity())) {
        throw MathError("the matrix is not a rotation: RᵀR ≠ I (its rows are not orthonormal)");
    }
    if (!(determinant(r) == Number(1))) throw MathError("the matrix is not a rotation: det R = −1, a reflection");
}

Solution solve_from_matrix(const Matrix3& r) {
    require_rotation_matrix(r);
    const Expr r_name = names::scalar("R");
    const Expr t = names::scalar("t");
    Solution s;
    s.given = ex::list({named(r_name, matrix_literal(r))});

    // R is a rotation: RᵀR = I and det R = 1.
    std::vector<Expr> cells;
    for (int row = 1; row <= 3; ++row) {
        for (int col = 1; col <= 3; ++col) cells.push_back(ex::num(entry(r, row, col)));
    }
    s.steps.push_back(step("from_matrix.check",
                           ex::list({ex::equals({ex::product({ex::sym("R", Decoration::None, {}, "T"), r_name}),
                                                 matrix_literal(Matrix3::identity())}),
                                     ex::equals({ex::determinant(3, 3, cells), ex::num(1)})})));

    // The trace and the diagonal: the largest picks the branch.
    const Number trace = entry(r, 1, 1) + entry(r, 2, 2) + entry(r, 3, 3);
    const std::array<Expr, 3> diagonal_names{entry_name(1, 1), entry_name(2, 2), entry_name(3, 3)};
    const std::array<Expr, 3> diagonal_values{paren_num(entry(r, 1, 1)), paren_num(entry(r, 2, 2)), paren_num(entry(r, 3, 3))};
    s.steps.push_back(step("from_matrix.trace",
                           ex::list({chain({t, ex::sum({diagonal_names[0], diagonal_names[1], diagonal_names[2]}),
                                            ex::sum({diagonal_values[0], diagonal_values[1], diagonal_values[2]}),
                                            ex::num(trace)}),
                                     named(diagonal_names[0], ex::num(entry(r, 1, 1))),
                                     named(diagonal_names[1], ex::num(entry(r, 2, 2))),
                                     named(diagonal_names[2], ex::num(entry(r, 3, 3)))})));

    const int branch = shepperd_branch(r);
    const Quaternion q = shepperd_quaternion(r, branch);
    const std::array<Number, 4> c = q.components();
    const std::array<int, 3> signs = diagonal_signs(branch);
    const Number square = Number(1) + Number(signs[0]) * entry(r, 1, 1) + Number(signs[1]) * entry(r, 2, 2) +
                          Number(signs[2]) * entry(r, 3, 3);
    const Number root = exact_or_approximate_sqrt(square);
    const std::size_t b = static_cast<std::size_t>(branch);

    // The root of the branch: w = √(1 + t)/2, or x = √(1 + R₁₁ − R₂₂ − R₃₃)/2 ...
    const Expr root_name = component_name(branch);
    std::vector<Expr> root_chain{root_name,
                                 ex::frac(ex::sqrt(branch == 0 ? ex::sum({ex::num(1), t}) : signed_sum(diagonal_names, signs)),
                                          ex::num(2)),
                                 ex::frac(ex::sqrt(branch == 0 ? ex::sum({ex::num(1), ex::num(trace)})
                                                               : signed_sum(diagonal_values, signs)),
                                          ex::num(2)),
                                 ex::frac(ex::sqrt(ex::num(square)), ex::num(2))};
    // √s/2 for a square-free integer s is written so already: no second time.
    const bool written = square.is_exact() && square.exact().is_rational() && root.is_exact() &&
                         root.exact().terms().size() == 1 && root.exact().terms()[0].coefficient == Rational(1) &&
                         root.exact().terms()[0].radicand != Integer(1) && is_integer(square);
    if (!written) root_chain.push_back(ex::num(c[b]));
    static constexpr std::array<const char*, 4> branch_phrases{"from_matrix.branch_w", "from_matrix.branch_x",
                                                               "from_matrix.branch_y", "from_matrix.branch_z"};
    s.steps.push_back(step(branch_phrases[b], chain(std::move(root_chain))));

    // The other three: divided by 4 times the root component.
    std::vector<Expr> divisions;
    for (int other = 0; other < 4; ++other) {
        if (other == branch) continue;
        const Pair pr = pair_of(branch, other);
        const auto joined = [&](const Expr& first, const Expr& second) {
            return ex::sum({first, pr.plus ? second : ex::neg(second)});
        };
        const Number numerator = pr.plus ? entry(r, pr.r1, pr.c1) + entry(r, pr.r2, pr.c2)
                                         : entry(r, pr.r1, pr.c1) - entry(r, pr.r2, pr.c2);
        divisions.push_back(chain(
            {component_name(other),
             ex::frac(joined(entry_name(pr.r1, pr.c1), entry_name(pr.r2, pr.c2)), ex::product({ex::num(4), root_name})),
             ex::frac(joined(ex::num(entry(r, pr.r1, pr.c1)), paren_num(entry(r, pr.r2, pr.c2))),
                      ex::product({ex::num(4), paren_num(c[b])})),
             ex::frac(ex::num(numerator), ex::num(Number(4) * c[b])),
             ex::num(c[static_cast<std::size_t>(other)])}));
    }
    s.steps.push_back(step("from_matrix.divide", ex::list(std::move(divisions))));

    // w ≥ 0: q and −q are the same rotation.
    const Quaternion answer = with_positive_sign(q);
    const Expr q_name = names::q();
    if (q.w.is_zero()) {
        s.steps.push_back(step(answer == q ? "from_matrix.sign_zero_kept" : "from_matrix.sign_zero_negated",
                               named(q_name, quaternion_literal(answer))));
    } else if (q.w.sign() < 0) {
        s.steps.push_back(step("from_matrix.sign_negated",
                               ex::list({named(ex::neg(q_name), quaternion_literal(answer))})));
    }
    s.notes.push_back(step("from_matrix.note.negated"));
    s.answer = make_answer(AnswerShape::Quaternion, values_of(answer), {}, named(q_name, quaternion_literal(answer)));
    return s;
}

} // namespace qtutor::solvers
