#pragma once

#include <vector>

#include "qtutor/core/model/expr.hpp"
#include "qtutor/core/math/matrix3.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/math/vec3.hpp"

// Expression-tree pieces every solver needs: number leaves in the chapter's
// forms, literals of quaternions, vectors and matrices, and equation chains
// that write ≈ wherever an approximate value appears.
namespace qtutor::solvers {

// One NumberForm per value of a literal; shorter lists mean Textbook for the rest.
using Forms = std::vector<NumberForm>;

// Whether n is an exact integer.
bool is_integer(const Number& n);
// RootInDenominator when n is one exact term r·√s with s > 1 (what dividing by
// a root gives: 1/√7), Textbook otherwise.
NumberForm root_form(const Number& n);
// The form the chapter uses for a value whose origin is unknown: 1/√6 and 2/√6
// (normalized components) rather than √6/6 and √6/3, but cos 45° stays √2/2.
NumberForm guessed_form(const Number& n);
// guessed_form of each value.
Forms guessed_forms(const std::vector<Number>& values);

// n in parentheses: the factors of (2)(3).
Expr paren_num(const Number& n, NumberForm form = NumberForm::Textbook);
// n as a factor written in front of something: bare for integers, else in
// parentheses, as in 2v⃗₂ and (√2/2)v̂.
Expr coefficient(const Number& n, NumberForm form = NumberForm::Textbook);
// n²: (−3)², (1/2)², 2².
Expr squared(const Number& n, NumberForm form = NumberForm::Textbook);
// The term c·e inside a sum: e for c = 1, −e for c = −1, −(|c| e) for negative c.
Expr scaled(const Number& c, const Expr& e, NumberForm form = NumberForm::Textbook);
// The product c e with c written as it is (negative allowed): 3(1,0,1), −2(1,0,1).
Expr times(const Number& c, const Expr& e, NumberForm form = NumberForm::Textbook);

// [w, x, y, z], (x, y, z) and 3×3 matrices of number leaves.
Expr quaternion_literal(const Quaternion& q, const Forms& forms = {});
Expr vector_literal(const Vec3& v, const Forms& forms = {});
Expr matrix_literal(const Matrix3& m, const Forms& forms = {});

// w + x i⃗ + y j⃗ + z k⃗ without its zero terms and with coefficients ±1 left
// out (5 + 2i⃗ + 6j⃗ − 4k⃗, −2i⃗ + 2k⃗); 0 when everything is zero.
Expr ijk_form(const Number& real, const Vec3& v);
Expr ijk_form(const Vec3& v);

// The tail √s = r of a root chain, r left out when it would print as √s again
// (√3), kept when the root simplifies (√9 = 3, √8 = 2√2).
std::vector<Expr> root_items(const Number& square, const Number& root);

// Whether the tree holds an approximate number leaf.
bool has_approximation(const Expr& e);
// The relation written before `next` in a chain: ≈ when it holds an approximate value, else =.
Relation link_to(const Expr& next);
// items[0] = items[1] ≈ items[2] ...: each link is ≈ exactly when its right side is approximate.
Expr chain(std::vector<Expr> items);

} // namespace qtutor::solvers
