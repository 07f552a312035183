#include "qtutor/core/math/rational.hpp"

#include "qtutor/core/base/errors.hpp"

namespace qtutor {

Rational::Rational(Integer numerator, Integer denominator) {
    if (denominator.is_zero()) throw MathError("division by zero");
    if (denominator.sign() < 0) {
        numerator = -numerator;
        denominator = -denominator;
    }
    const Integer g = gcd(numerator, denominator);
    if (!g.is_one() && !g.is_zero()) {
        numerator /= g;
        denominator /= g;
    }
    m_num = std::move(numerator);
    m_den = std::move(denominator);
}

Rational Rational::operator-() const {
    Rational r;
    r.m_num = -m_num;
    r.m_den = m_den;
    return r;
}

Rational& Rational::operator+=(const Rational& other) {
    if (m_den.is_one() && other.m_den.is_one()) {
        m_num += other.m_num;
        return *this;
    }
    // Work over lcm(den) rather than den*den to keep intermediates small.
    const Integer g = gcd(m_den, other.m_den);
    Integer left = m_num * (other.m_den / g);
    left += other.m_num * (m_den / g);
    *this = Rational(std::move(left), (m_den / g) * other.m_den);
    return *this;
}

Rational& Rational::operator-=(const Rational& other) { return *this += -other; }

Rational& Rational::operator*=(const Rational& other) {
    // Cross-cancel first, so the intermediates stay as small as the result.
    const Integer g1 = gcd(m_num, other.m_den);
    const Integer g2 = gcd(other.m_num, m_den);
    Integer a = g1.is_one() || g1.is_zero() ? m_num : m_num / g1;
    Integer d = g1.is_one() || g1.is_zero() ? other.m_den : other.m_den / g1;
    Integer c = g2.is_one() || g2.is_zero() ? other.m_num : other.m_num / g2;
    Integer b = g2.is_one() || g2.is_zero() ? m_den : m_den / g2;
    // Already in lowest terms: a/b and c/d were, and the cross factors are gone.
    m_num = a * c;
    m_den = b * d;
    if (m_num.is_zero()) m_den = 1;
    return *this;
}

Rational& Rational::operator/=(const Rational& other) {
    if (other.m_num.is_zero()) throw MathError("division by zero");
    Rational reciprocal;
    reciprocal.m_num = other.m_num.sign() < 0 ? -other.m_den : other.m_den;
    reciprocal.m_den = other.m_num.abs();
    return *this *= reciprocal;
}

std::strong_ordering operator<=>(const Rational& a, const Rational& b) {
    if (a.m_den == b.m_den) return a.m_num <=> b.m_num;
    return a.m_num * b.m_den <=> b.m_num * a.m_den;
}

} // namespace qtutor
