// Candidates of the quaternion-algebra kinds: sections 1–5 and 9.a.
#include <algorithm>
#include <utility>
#include <vector>

#include "qtutor/core/generate/kind_generators.hpp"

namespace qtutor::generators {

namespace {

bool perfect_square_wanted(Kind kind, const DifficultyRange& range) {
    return std::find(range.perfect_square_norm.begin(), range.perfect_square_norm.end(), kind) !=
           range.perfect_square_norm.end();
}

Problem with_quaternions(Kind kind, std::vector<Quaternion> quaternions) {
    Problem p;
    p.kind = kind;
    p.quaternions = std::move(quaternions);
    return p;
}

} // namespace

std::optional<Problem> parts_candidate(Kind kind, OperandForm, DrawContext& draw) {
    // Both parts present, so the exercise asks for something in each.
    Quaternion q = draw.quaternion();
    if (q.w.is_zero() || q.vector().is_zero()) return std::nullopt;
    return with_quaternions(kind, {q});
}

std::optional<Problem> from_parts_candidate(Kind kind, OperandForm, DrawContext& draw) {
    Problem p;
    p.kind = kind;
    p.scalars = {draw.nonzero_component()};
    p.vector = draw.vector();
    return p;
}

std::optional<Problem> norm_candidate(Kind kind, OperandForm, DrawContext& draw) {
    return with_quaternions(kind, {draw.quaternion()});
}

std::optional<Problem> perfect_square_candidate(Kind kind, OperandForm, DrawContext& draw) {
    Quaternion q = draw.quaternion(); // nonzero: N(q) ≠ 0
    if (perfect_square_wanted(kind, draw.range()) && !has_perfect_square_norm(q)) return std::nullopt;
    // Normalizing a unit quaternion asks nothing.
    if (kind == Kind::Normalize && norm_squared(q) == Number(1)) return std::nullopt;
    return with_quaternions(kind, {q});
}

std::optional<Problem> conjugate_candidate(Kind kind, OperandForm, DrawContext& draw) {
    Quaternion q = draw.quaternion();
    if (q.vector().is_zero()) return std::nullopt; // q̃ = q would ask nothing
    return with_quaternions(kind, {q});
}

std::optional<Problem> two_quaternions_candidate(Kind kind, OperandForm, DrawContext& draw) {
    Quaternion q1 = draw.quaternion();
    Quaternion q2 = draw.quaternion();
    if (q1 == q2) return std::nullopt;
    return with_quaternions(kind, {q1, q2});
}

std::optional<Problem> combine_candidate(Kind kind, OperandForm, DrawContext& draw) {
    const std::int64_t a = draw.scalar();
    const std::int64_t b = draw.scalar();
    if (a == 1 && b == 1) return std::nullopt; // that is `add`
    Quaternion q1 = draw.quaternion();
    Quaternion q2 = draw.quaternion();
    if (q1 == q2) return std::nullopt;
    Problem p = with_quaternions(kind, {q1, q2});
    p.scalars = {Number(a), Number(b)};
    return p;
}

std::optional<Problem> product_candidate(Kind kind, OperandForm, DrawContext& draw) {
    // Vector parts that are not parallel, so the cross product has something to do.
    Quaternion q1 = draw.quaternion();
    Quaternion q2 = draw.quaternion();
    if (cross(q1.vector(), q2.vector()).is_zero()) return std::nullopt;
    return with_quaternions(kind, {q1, q2});
}

std::optional<Problem> units_candidate(Kind kind, OperandForm, DrawContext& draw) {
    const UnitsRange& range = draw.range().units;
    const auto count = draw.rng().uniform(range.factors_min, range.factors_max);
    Problem p;
    p.kind = kind;
    Quaternion running;
    int reversed = 0; // products of two different units met in the order j i, k j, i k
    for (std::int64_t n = 0; n < count; ++n) {
        const auto unit = draw.rng().uniform(1, 3);
        const Number sign(draw.rng().chance(range.negative_percent) ? -1 : 1);
        const Quaternion plain{Number(0), Number(unit == 1 ? 1 : 0), Number(unit == 2 ? 1 : 0), Number(unit == 3 ? 1 : 0)};
        p.units.push_back(sign * plain);
        if (n == 0) {
            running = plain;
            continue;
        }
        const Quaternion unsigned_running{running.w.abs(), running.x.abs(), running.y.abs(), running.z.abs()};
        const Quaternion next = unsigned_running * plain;
        if (running.w.is_zero() && next.w.is_zero() && (next.x + next.y + next.z).sign() < 0) ++reversed;
        running = running * plain;
    }
    // An even number of reversed products would give the same answer commuted: order must matter.
    if (reversed % 2 == 0) return std::nullopt;
    return p;
}

std::optional<Problem> vector_candidate(Kind kind, OperandForm, DrawContext& draw) {
    Problem p;
    p.kind = kind;
    p.vector = draw.vector();
    return p;
}

} // namespace qtutor::generators
