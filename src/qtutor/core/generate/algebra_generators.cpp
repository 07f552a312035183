// Candidates of the quaternion-algebra kinds: sections 1–5 and 9.a.
#include <algorithm>
#include <stdexcept>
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

std::optional<Problem> algebra_candidate(Kind kind, DrawContext& draw) {
    const DifficultyRange& range = draw.range();
    switch (kind) {
        case Kind::Parts: {
            // Both parts present, so the exercise asks for something in each.
            Quaternion q = draw.quaternion();
            if (q.w.is_zero() || q.vector().is_zero()) return std::nullopt;
            return with_quaternions(kind, {q});
        }
        case Kind::FromParts: {
            Problem p;
            p.kind = kind;
            p.scalars = {draw.nonzero_component()};
            p.vector = draw.vector();
            return p;
        }
        case Kind::Norm:
            return with_quaternions(kind, {draw.quaternion()});
        case Kind::Length:
        case Kind::Normalize:
        case Kind::Inverse: {
            Quaternion q = draw.quaternion(); // nonzero: N(q) ≠ 0
            if (perfect_square_wanted(kind, range) && !has_perfect_square_norm(q)) return std::nullopt;
            // Normalizing a unit quaternion asks nothing.
            if (kind == Kind::Normalize && norm_squared(q) == Number(1)) return std::nullopt;
            return with_quaternions(kind, {q});
        }
        case Kind::Conjugate: {
            Quaternion q = draw.quaternion();
            if (q.vector().is_zero()) return std::nullopt; // q̃ = q would ask nothing
            return with_quaternions(kind, {q});
        }
        case Kind::Dot:
        case Kind::Add: {
            Quaternion q1 = draw.quaternion();
            Quaternion q2 = draw.quaternion();
            if (q1 == q2) return std::nullopt;
            return with_quaternions(kind, {q1, q2});
        }
        case Kind::Combine: {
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
        case Kind::Product: {
            // Vector parts that are not parallel, so the cross product has something to do.
            Quaternion q1 = draw.quaternion();
            Quaternion q2 = draw.quaternion();
            if (cross(q1.vector(), q2.vector()).is_zero()) return std::nullopt;
            return with_quaternions(kind, {q1, q2});
        }
        case Kind::Vector: {
            Problem p;
            p.kind = kind;
            p.vector = draw.vector();
            return p;
        }
        default:
            break;
    }
    throw std::logic_error("algebra_candidate: not an algebra kind");
}

} // namespace qtutor::generators
