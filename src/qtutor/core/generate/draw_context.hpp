#pragma once

#include <cstdint>

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/core/math/number.hpp"
#include "qtutor/core/math/quaternion.hpp"
#include "qtutor/core/base/random.hpp"
#include "qtutor/core/math/vec3.hpp"

// Internal to the exercise generators: the primitive draws every kind builds on.
namespace qtutor::generators {

// Draws numbers, quaternions, vectors, axes and angles from one difficulty's
// ranges with one generator. Every draw is exact, so a problem never depends on
// floating point. Throws qtutor::Error when a range cannot give what is asked
// (an axis range of only zeros, an empty angle set): a content bug.
class DrawContext {
public:
    DrawContext(const DifficultyRange& range, SplitMix64& rng) : m_range(range), m_rng(rng) {}

    // The ranges and the generator every draw uses.
    const DifficultyRange& range() const { return m_range; }
    SplitMix64& rng() { return m_rng; }

    // One component: an integer, a fraction or a multiple of a root, as the range says.
    Number component();
    // One component that is not zero.
    Number nonzero_component();
    // A quaternion with at least components.min_nonzero nonzero components.
    Quaternion quaternion();
    // A vector with at least components.vector_min_nonzero nonzero components.
    Vec3 vector();
    // A nonzero integer axis from the axis range.
    Vec3 axis();
    // An angle from `angles`; `halved` says the kind uses θ/2 (for avoid_exact).
    Angle angle(const AngleRange& angles, bool halved);
    // An exact unit quaternion with a nonzero vector part, as unit_quaternions says.
    Quaternion unit_quaternion();
    // The same with w ≥ 0, for a rotation to perform: q and −q turn alike, and
    // w ≥ 0 turns by at most 180° (340° is really −20°).
    Quaternion rotation_by_at_most_half_a_turn();
    // A nonzero integer in [−scalar_max, scalar_max].
    std::int64_t scalar();

    // Whether any draw so far took an axis or an angle: whether a sheet plan's
    // choice of them reaches the kind.
    bool drew_rotation() const { return m_drew_rotation; }

private:
    std::int64_t nonzero_integer(std::int64_t max);
    Quaternion normalized_integer_quaternion();

    const DifficultyRange& m_range;
    SplitMix64& m_rng;
    bool m_drew_rotation = false;
};

// How many of the components are nonzero.
int nonzero_count(const Quaternion& q);
int nonzero_count(const Vec3& v);
// Whether every component is exact.
bool is_exact(const Quaternion& q);
// Whether N(q) is the square of a rational, so that L(q) is rational.
bool has_perfect_square_norm(const Quaternion& q);

} // namespace qtutor::generators
