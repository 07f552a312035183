#include "qtutor/core/generate/draw_context.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/math/rotation.hpp"
#include "qtutor/core/math/trig.hpp"

namespace qtutor::generators {

namespace {

// Bounds the redraws of one primitive; only a range that cannot satisfy its own
// constraints gets near it.
constexpr int max_primitive_attempts = 10'000;

[[noreturn]] void range_too_narrow(const std::string& what) {
    throw Error("content/sections.json: the difficulty range cannot give " + what);
}

template <typename T>
const T& pick(SplitMix64& rng, const std::vector<T>& items) {
    return items[static_cast<std::size_t>(rng.uniform(0, static_cast<std::int64_t>(items.size()) - 1))];
}

} // namespace

std::int64_t DrawContext::nonzero_integer(std::int64_t max) {
    if (max < 1) range_too_narrow("a nonzero integer in [-" + std::to_string(max) + ", " + std::to_string(max) + "]");
    // 1..max are positive, max+1..2max map to −max..−1: one draw, no rejection.
    const std::int64_t v = m_rng.uniform(1, 2 * max);
    return v <= max ? v : max - v;
}

Number DrawContext::component() {
    const ComponentRange& c = m_range.components;
    if (!c.fraction_denominators.empty() && m_rng.chance(c.fraction_percent)) {
        const std::int64_t den = pick(m_rng, c.fraction_denominators);
        // A genuine fraction: a numerator that is not a multiple of the denominator.
        for (int attempt = 0; attempt < max_primitive_attempts; ++attempt) {
            const std::int64_t num = nonzero_integer(c.fraction_numerator_max);
            if (num % den != 0) return Number(Rational(num, den));
        }
        range_too_narrow("a fraction with denominator " + std::to_string(den));
    }
    if (!c.root_radicands.empty() && m_rng.chance(c.root_percent)) {
        const std::int64_t radicand = pick(m_rng, c.root_radicands);
        return Number(Exact::sqrt_of(radicand, Rational(nonzero_integer(c.root_coefficient_max))));
    }
    return Number(m_rng.uniform(-c.max, c.max));
}

Number DrawContext::nonzero_component() {
    for (int attempt = 0; attempt < max_primitive_attempts; ++attempt) {
        Number n = component();
        if (!n.is_zero()) return n;
    }
    range_too_narrow("a nonzero component");
}

Quaternion DrawContext::quaternion() {
    for (int attempt = 0; attempt < max_primitive_attempts; ++attempt) {
        Quaternion q{component(), component(), component(), component()};
        if (nonzero_count(q) >= m_range.components.min_nonzero && !q.is_zero()) return q;
    }
    range_too_narrow("a quaternion with " + std::to_string(m_range.components.min_nonzero) + " nonzero components");
}

Vec3 DrawContext::vector() {
    for (int attempt = 0; attempt < max_primitive_attempts; ++attempt) {
        Vec3 v{component(), component(), component()};
        if (nonzero_count(v) >= m_range.components.vector_min_nonzero && !v.is_zero()) return v;
    }
    range_too_narrow("a vector with " + std::to_string(m_range.components.vector_min_nonzero) +
                     " nonzero components");
}

Vec3 DrawContext::axis() {
    m_drew_rotation = true;
    const AxisRange& axes = m_range.axes;
    if (!axes.list.empty()) {
        std::array<std::int64_t, 3> a = pick(m_rng, axes.list);
        if (axes.permute) {
            // The six orders of (x, y, z), then a sign for each nonzero component.
            static constexpr std::array<std::array<int, 3>, 6> orders{
                {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
            const auto& order = orders[static_cast<std::size_t>(m_rng.uniform(0, 5))];
            a = {a[static_cast<std::size_t>(order[0])], a[static_cast<std::size_t>(order[1])],
                 a[static_cast<std::size_t>(order[2])]};
            for (auto& c : a) {
                if (c != 0 && m_rng.chance(50)) c = -c;
            }
        }
        if (a == std::array<std::int64_t, 3>{0, 0, 0}) range_too_narrow("a nonzero axis (the list has (0, 0, 0))");
        return {Number(a[0]), Number(a[1]), Number(a[2])};
    }
    for (int attempt = 0; attempt < max_primitive_attempts; ++attempt) {
        Vec3 v{Number(m_rng.uniform(-axes.max, axes.max)), Number(m_rng.uniform(-axes.max, axes.max)),
               Number(m_rng.uniform(-axes.max, axes.max))};
        if (!v.is_zero()) return v;
    }
    range_too_narrow("a nonzero axis");
}

Angle DrawContext::angle(const AngleRange& angles, bool halved) {
    m_drew_rotation = true;
    std::vector<std::int64_t> candidates;
    if (!angles.degrees.empty()) {
        candidates = angles.degrees;
    } else if (angles.general_step > 0) {
        for (std::int64_t d = angles.general_min; d <= angles.general_max; d += angles.general_step) {
            candidates.push_back(d);
        }
    }
    if (angles.avoid_exact) {
        std::erase_if(candidates, [halved](std::int64_t d) {
            return exact_cos(halved ? Rational(d, 2) : Rational(d)).has_value();
        });
    }
    if (candidates.empty()) range_too_narrow("an angle (the angle set is empty)");
    return Angle::from_degrees(Number(pick(m_rng, candidates)));
}

Quaternion DrawContext::normalized_integer_quaternion() {
    const UnitQuaternionRange& unit = m_range.unit_quaternions;
    const std::int64_t max = unit.normalized_max;
    for (int attempt = 0; attempt < max_primitive_attempts; ++attempt) {
        Quaternion q{Number(m_rng.uniform(-max, max)), Number(m_rng.uniform(-max, max)),
                     Number(m_rng.uniform(-max, max)), Number(m_rng.uniform(-max, max))};
        // Two nonzero components at least: one alone would normalize to ±1, ±i, ±j, ±k.
        if (nonzero_count(q) < 2 || q.vector().is_zero()) continue;
        if (unit.normalized_perfect_square && !has_perfect_square_norm(q)) continue;
        return normalized(q);
    }
    range_too_narrow("an integer quaternion to normalize");
}

Quaternion DrawContext::unit_quaternion() {
    const UnitQuaternionRange& unit = m_range.unit_quaternions;
    // Inputs stay exact: a rotation with no exact form is redrawn (rotations_only)
    // or replaced by a normalized quaternion.
    for (int attempt = 0; attempt < (unit.rotations_only ? max_primitive_attempts : 1); ++attempt) {
        if (!unit.rotations_only && !m_rng.chance(unit.rotation_percent)) break;
        const Vec3 a = axis();
        const Angle theta = angle(m_range.angles, true);
        Quaternion q = rotation_quaternion(a, theta);
        if (is_exact(q) && !q.vector().is_zero()) return q;
    }
    if (unit.rotations_only) {
        throw Error("none of the angles gives an exact rotation quaternion (60, 90, 120 and 180 do, for example)");
    }
    return normalized_integer_quaternion();
}

Quaternion DrawContext::rotation_by_at_most_half_a_turn() {
    const Quaternion q = unit_quaternion();
    return q.w.sign() < 0 ? -q : q;
}

std::int64_t DrawContext::scalar() { return nonzero_integer(m_range.scalar_max); }

int nonzero_count(const Quaternion& q) {
    const auto c = q.components();
    return static_cast<int>(std::count_if(c.begin(), c.end(), [](const Number& n) { return !n.is_zero(); }));
}

int nonzero_count(const Vec3& v) {
    const auto c = v.components();
    return static_cast<int>(std::count_if(c.begin(), c.end(), [](const Number& n) { return !n.is_zero(); }));
}

bool is_exact(const Quaternion& q) {
    const auto c = q.components();
    return std::all_of(c.begin(), c.end(), [](const Number& n) { return n.is_exact(); });
}

bool has_perfect_square_norm(const Quaternion& q) {
    const Number n = norm_squared(q);
    if (!n.is_exact() || !n.exact().is_rational()) return false;
    const auto root = n.exact().sqrt();
    return root.has_value() && root->is_rational();
}

} // namespace qtutor::generators
