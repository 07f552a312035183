#include "qtutor/core/math/rational.hpp"

#include <limits>
#include <numeric>

#include "qtutor/core/base/errors.hpp"

namespace qtutor {

namespace {

__extension__ using Int128 = __int128;

// The 64-bit fast paths: the old engine's checked arithmetic, used while every
// value fits; false (nothing computed) when one would overflow, and the
// operation then runs on Integers.
bool fits(std::int64_t v) { return v != std::numeric_limits<std::int64_t>::min(); }

bool small_sum(std::int64_t an, std::int64_t ad, std::int64_t bn, std::int64_t bd, std::int64_t& num, std::int64_t& den) {
    // Work over lcm(den) rather than den*den to keep intermediates small.
    const std::int64_t g = std::gcd(ad, bd);
    std::int64_t left;
    std::int64_t right;
    if (__builtin_mul_overflow(an, bd / g, &left) || __builtin_mul_overflow(bn, ad / g, &right) ||
        __builtin_add_overflow(left, right, &num) || __builtin_mul_overflow(ad / g, bd, &den) || !fits(num)) {
        return false;
    }
    const std::int64_t common = std::gcd(num < 0 ? -num : num, den);
    if (common > 1) {
        num /= common;
        den /= common;
    }
    if (num == 0) den = 1;
    return true;
}

bool small_product(std::int64_t an, std::int64_t ad, std::int64_t bn, std::int64_t bd, std::int64_t& num,
                   std::int64_t& den) {
    // Cross-cancel first: a/b and c/d are in lowest terms, so the product then is too.
    const std::int64_t g1 = std::gcd(an < 0 ? -an : an, bd);
    const std::int64_t g2 = std::gcd(bn < 0 ? -bn : bn, ad);
    const std::int64_t a = g1 > 1 ? an / g1 : an;
    const std::int64_t d = g1 > 1 ? bd / g1 : bd;
    const std::int64_t c = g2 > 1 ? bn / g2 : bn;
    const std::int64_t b = g2 > 1 ? ad / g2 : ad;
    if (__builtin_mul_overflow(a, c, &num) || __builtin_mul_overflow(b, d, &den) || !fits(num)) return false;
    if (num == 0) den = 1;
    return true;
}

} // namespace

bool Rational::apply_small(const Rational& other, SmallFormula formula) {
    if (!(m_num.is_small() && m_den.is_small() && other.m_num.is_small() && other.m_den.is_small())) return false;
    std::int64_t num;
    std::int64_t den;
    if (!formula(m_num.small_value(), m_den.small_value(), other.m_num.small_value(), other.m_den.small_value(), num, den)) {
        return false;
    }
    m_num = num;
    m_den = den;
    return true;
}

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
    if (apply_small(other, small_sum)) return *this;
    const Integer g = gcd(m_den, other.m_den);
    Integer left = m_num * (other.m_den / g);
    left += other.m_num * (m_den / g);
    *this = Rational(std::move(left), (m_den / g) * other.m_den);
    return *this;
}

Rational& Rational::operator-=(const Rational& other) { return *this += -other; }

Rational& Rational::operator*=(const Rational& other) {
    if (apply_small(other, small_product)) return *this;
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
    if (a.m_num.is_small() && a.m_den.is_small() && b.m_num.is_small() && b.m_den.is_small()) {
        // Exact through 128-bit cross products.
        return static_cast<Int128>(a.m_num.small_value()) * b.m_den.small_value() <=>
               static_cast<Int128>(b.m_num.small_value()) * a.m_den.small_value();
    }
    if (a.m_den == b.m_den) return a.m_num <=> b.m_num;
    return a.m_num * b.m_den <=> b.m_num * a.m_den;
}

} // namespace qtutor
