#pragma once

// What the golden tests of chapter 7 (test_chapter_*.cpp) share: numbers and
// problems written briefly, and walks through solutions and expression trees.

#include <cstdint>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/core/solve/solve.hpp"

namespace qtutor::testing {

// ---- numbers and problems -------------------------------------------------

inline Number root(std::int64_t n, Rational c = 1) { return Exact::sqrt_of(n, c); }
inline Number frac(std::int64_t p, std::int64_t q) { return Rational(p, q); }

inline Quaternion quat(Number w, Number x, Number y, Number z) { return Quaternion{w, x, y, z}; }
inline Vec3 vec(Number x, Number y, Number z) { return Vec3{x, y, z}; }

inline Problem with_q(Kind kind, std::vector<Quaternion> qs) {
    Problem p;
    p.kind = kind;
    p.quaternions = std::move(qs);
    return p;
}

inline Problem with_axis(Kind kind, Vec3 axis, Number degrees) {
    Problem p;
    p.kind = kind;
    p.axis = axis;
    p.angle = Angle::from_degrees(degrees);
    return p;
}

// ---- walking solutions and trees ------------------------------------------

inline void walk_steps(const std::vector<Step>& steps, const std::function<void(const Step&)>& visit) {
    for (const auto& s : steps) {
        visit(s);
        walk_steps(s.substeps, visit);
    }
}

// The first step with this phrase, searched depth first through substeps; throws when absent.
inline const Step& find_step(const std::vector<Step>& steps, const std::string& phrase) {
    const Step* found = nullptr;
    walk_steps(steps, [&](const Step& s) {
        if (!found && s.phrase == phrase) found = &s;
    });
    if (!found) throw std::runtime_error("no step " + phrase);
    return *found;
}

inline std::vector<const Step*> all_steps(const std::vector<Step>& steps, const std::string& phrase) {
    std::vector<const Step*> out;
    walk_steps(steps, [&](const Step& s) {
        if (s.phrase == phrase) out.push_back(&s);
    });
    return out;
}

inline void walk_expr(const Expr& e, const std::function<void(const ExprNode&)>& visit) {
    if (!e) return;
    visit(e.node());
    for (const auto& c : e->children) walk_expr(c, visit);
}

inline std::vector<const ExprNode*> nodes_where(const Expr& e, const std::function<bool(const ExprNode&)>& pred) {
    std::vector<const ExprNode*> out;
    walk_expr(e, [&](const ExprNode& n) {
        if (pred(n)) out.push_back(&n);
    });
    return out;
}

// The last item of a chain a = b = … = z.
inline const Expr& last(const Expr& chain) {
    if (!chain || chain->kind != ExprKind::Chain) throw std::runtime_error("not a chain");
    return chain->children.back();
}

inline const Expr& item(const Expr& chain, std::size_t i) {
    if (!chain || chain->kind != ExprKind::Chain || i >= chain->children.size()) throw std::runtime_error("no chain item");
    return chain->children[i];
}

// The values of a tuple or matrix whose cells are number leaves.
inline std::vector<Number> leaf_values(const Expr& e) {
    if (!e || (e->kind != ExprKind::Tuple && e->kind != ExprKind::Matrix)) throw std::runtime_error("not a literal");
    std::vector<Number> out;
    for (const auto& c : e->children) {
        if (c->kind != ExprKind::Number) throw std::runtime_error("cell is not a number leaf");
        out.push_back(c->number);
    }
    return out;
}

inline std::vector<NumberForm> leaf_forms(const Expr& e) {
    std::vector<NumberForm> out;
    for (const auto& c : e->children) out.push_back(c->form);
    return out;
}

inline Number leaf(const Expr& e) {
    if (!e || e->kind != ExprKind::Number) throw std::runtime_error("not a number leaf");
    return e->number;
}

inline std::vector<Number> values(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
inline std::vector<Number> values(const Vec3& v) { return {v.x, v.y, v.z}; }

inline bool has_relation(const Expr& e, Relation r) {
    return !nodes_where(e, [&](const ExprNode& n) {
                return n.kind == ExprKind::Chain &&
                       std::find(n.relations.begin(), n.relations.end(), r) != n.relations.end();
            }).empty();
}

// Every number leaf of a tree.
inline std::vector<Number> numbers_in(const Expr& e) {
    std::vector<Number> out;
    walk_expr(e, [&](const ExprNode& n) {
        if (n.kind == ExprKind::Number) out.push_back(n.number);
    });
    return out;
}

inline constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

} // namespace qtutor::testing
