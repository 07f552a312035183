#pragma once

#include <string>

#include "qtutor/core/model/expr.hpp"

// The names of the chapter's mathematics as symbols (q₁, q̃, v⃗₁, v̂, i⃗, θ)
// and the few symbolic operations written between them (N(q), q₁ • q₂, v⃗₁ × v⃗₂).
namespace qtutor::solvers::names {

// q, q₁, q_n.
inline Expr q(std::string subscript = {}) { return ex::sym("q", Decoration::None, std::move(subscript)); }
// q̃, q̃_n.
inline Expr q_tilde(std::string subscript = {}) { return ex::sym("q", Decoration::Tilde, std::move(subscript)); }
// q⁻¹.
inline Expr q_inverse() { return ex::sym("q", Decoration::None, {}, "-1"); }
// A plain scalar name: a, a₁, w, x.
inline Expr scalar(std::string base, std::string subscript = {}) {
    return ex::sym(std::move(base), Decoration::None, std::move(subscript));
}
// A vector name with an arrow: v⃗, v⃗₁, u⃗.
inline Expr arrow(std::string base, std::string subscript = {}, std::string superscript = {}) {
    return ex::sym(std::move(base), Decoration::Vec, std::move(subscript), std::move(superscript));
}
// A unit vector name: v̂.
inline Expr hat(std::string base) { return ex::sym(std::move(base), Decoration::Hat); }

inline Expr unit_i() { return arrow("i"); }
inline Expr unit_j() { return arrow("j"); }
inline Expr unit_k() { return arrow("k"); }
inline Expr theta() { return ex::sym("theta"); }
inline Expr pi() { return ex::sym("pi"); }
inline Expr e() { return ex::sym("e"); }
// θ/2.
inline Expr half_theta() { return ex::frac(theta(), ex::num(2)); }

// N(x) and L(x).
inline Expr norm_of(Expr x) { return ex::apply(Function::N, std::move(x)); }
inline Expr length_of(Expr x) { return ex::apply(Function::L, std::move(x)); }
// a • b and a × b.
inline Expr dot(Expr a, Expr b) { return ex::product({std::move(a), std::move(b)}, ProductStyle::Bullet); }
inline Expr cross(Expr a, Expr b) { return ex::product({std::move(a), std::move(b)}, ProductStyle::Cross); }

} // namespace qtutor::solvers::names
