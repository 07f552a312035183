#include "qtutor/core/math/rational.hpp"

#include <limits>

#include "qtutor/core/base/checked_int.hpp"
#include "qtutor/core/base/errors.hpp"

namespace qtutor {

namespace {

// INT64_MIN has no negation; refusing it keeps every sign flip safe.
void refuse_min(std::int64_t v) {
    if (v == std::numeric_limits<std::int64_t>::min()) throw OverflowError();
}

} // namespace

Rational::Rational(std::int64_t value) : m_num(value) { refuse_min(value); }

Rational::Rational(std::int64_t numerator, std::int64_t denominator) {
    refuse_min(numerator);
    refuse_min(denominator);
    if (denominator == 0) throw MathError("division by zero");
    if (denominator < 0) {
        numerator = -numerator;
        denominator = -denominator;
    }
    const std::int64_t g = gcd64(numerator, denominator);
    m_num = g > 1 ? numerator / g : numerator;
    m_den = g > 1 ? denominator / g : denominator;
}

Rational Rational::operator-() const {
    Rational r;
    r.m_num = -m_num; // safe: INT64_MIN is refused on construction
    r.m_den = m_den;
    return r;
}

Rational& Rational::operator+=(const Rational& other) {
    // Work over lcm(den) rather than den*den to keep intermediates small.
    const std::int64_t g = gcd64(m_den, other.m_den);
    const std::int64_t left = checked_mul(m_num, other.m_den / g);
    const std::int64_t right = checked_mul(other.m_num, m_den / g);
    *this = Rational(checked_add(left, right), checked_mul(m_den / g, other.m_den));
    return *this;
}

Rational& Rational::operator-=(const Rational& other) { return *this += -other; }

Rational& Rational::operator*=(const Rational& other) {
    // Cross-cancel first, so a product that fits is never reported as overflow.
    const std::int64_t g1 = gcd64(m_num, other.m_den);
    const std::int64_t g2 = gcd64(other.m_num, m_den);
    const std::int64_t a = g1 > 1 ? m_num / g1 : m_num;
    const std::int64_t d = g1 > 1 ? other.m_den / g1 : other.m_den;
    const std::int64_t c = g2 > 1 ? other.m_num / g2 : other.m_num;
    const std::int64_t b = g2 > 1 ? m_den / g2 : m_den;
    *this = Rational(checked_mul(a, c), checked_mul(b, d));
    return *this;
}

Rational& Rational::operator/=(const Rational& other) {
    if (other.m_num == 0) throw MathError("division by zero");
    Rational reciprocal;
    reciprocal.m_num = other.m_num < 0 ? -other.m_den : other.m_den;
    reciprocal.m_den = other.m_num < 0 ? -other.m_num : other.m_num;
    return *this *= reciprocal;
}

std::strong_ordering operator<=>(const Rational& a, const Rational& b) {
    // Compare a/b with c/d exactly through 128-bit cross products.
    const Int128 left = static_cast<Int128>(a.m_num) * b.m_den;
    const Int128 right = static_cast<Int128>(b.m_num) * a.m_den;
    if (left < right) return std::strong_ordering::less;
    if (left > right) return std::strong_ordering::greater;
    return std::strong_ordering::equal;
}

} // namespace qtutor
