// compute_answer: the plain answer of a candidate problem, to catch overflow early.
#include "qtutor/core/generate/kind_generators.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/math/trig.hpp"

namespace qtutor::generators {

namespace {

// Sign and zero tests are where multi-root numbers overflow (they square their
// terms); touch every component the way the printers and checkers will.
void touch(const Number& n) { (void)n.sign(); }
void touch(const Quaternion& q) {
    for (const auto& c : q.components()) touch(c);
}
void touch(const Vec3& v) {
    for (const auto& c : v.components()) touch(c);
}
void touch(const Matrix3& m) {
    for (const auto& row : m.rows) {
        for (const auto& c : row) touch(c);
    }
}

} // namespace

void compute_answer(const Problem& p) {
    const auto& qs = p.quaternions;
    switch (p.kind) {
        case Kind::Parts:
        case Kind::Conjugate:
            touch(conjugate(qs.at(0)));
            return;
        case Kind::FromParts:
        case Kind::Vector:
            touch(*p.vector);
            return;
        case Kind::Norm:
            touch(norm_squared(qs.at(0)));
            return;
        case Kind::Length:
            touch(length(qs.at(0)));
            return;
        case Kind::Normalize:
            touch(normalized(qs.at(0)));
            return;
        case Kind::Inverse:
            touch(inverse(qs.at(0)));
            return;
        case Kind::Dot:
            touch(dot(qs.at(0), qs.at(1)));
            return;
        case Kind::Add:
            touch(qs.at(0) + qs.at(1));
            return;
        case Kind::Combine:
            touch(p.scalars.at(0) * qs.at(0) + p.scalars.at(1) * qs.at(1));
            return;
        case Kind::Product:
            touch(qs.at(0) * qs.at(1));
            touch(qs.at(1) * qs.at(0));
            return;
        case Kind::Angle: {
            const Number n1 = norm_squared(qs.at(0));
            const Number n2 = norm_squared(qs.at(1));
            const Number d = dot(qs.at(0), qs.at(1));
            touch(d);
            // Both ways the solver may take: normalize first, or divide the dot by L(q₁)L(q₂).
            touch(dot(normalized(qs.at(0)), normalized(qs.at(1))));
            touch(acos_of(d / (length(qs.at(0)) * length(qs.at(1)))).degrees);
            touch(n1 * n2);
            return;
        }
        case Kind::Rotation:
        case Kind::Exp:
            touch(rotation_quaternion(*p.axis, *p.angle));
            return;
        case Kind::Rodrigues:
            touch(rodrigues_matrix(*p.axis, *p.angle));
            touch(rotation_matrix(rotation_quaternion(*p.axis, *p.angle)));
            return;
        case Kind::Rotate: {
            const Quaternion q = qs.empty() ? rotation_quaternion(*p.axis, *p.angle) : qs.at(0);
            touch(rotate(q, *p.vector));
            return;
        }
        case Kind::Matrix:
            touch(rotation_matrix(qs.at(0)));
            return;
    }
}

} // namespace qtutor::generators
