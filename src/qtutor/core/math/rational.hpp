#pragma once

#include <compare>
#include <cstdint>

#include "qtutor/core/math/integer.hpp"

namespace qtutor {

// An exact fraction num/den in lowest terms with den > 0, on Integers of any
// size (up to Integer's digit limit, beyond which OverflowError is thrown);
// division by zero throws MathError.
class Rational {
public:
    Rational() = default;
    Rational(std::int64_t value) : m_num(value) {} // NOLINT(google-explicit-constructor): integers are rationals
    Rational(Integer value) : m_num(std::move(value)) {} // NOLINT(google-explicit-constructor)
    Rational(Integer numerator, Integer denominator);

    const Integer& num() const { return m_num; }
    const Integer& den() const { return m_den; }

    bool is_zero() const { return m_num.is_zero(); }
    bool is_integer() const { return m_den.is_one(); }
    int sign() const { return m_num.sign(); }
    double to_double() const { return static_cast<double>(to_long_double()); }
    long double to_long_double() const { return ratio_to_long_double(m_num, m_den); }

    Rational operator-() const;
    Rational& operator+=(const Rational& other);
    Rational& operator-=(const Rational& other);
    Rational& operator*=(const Rational& other);
    Rational& operator/=(const Rational& other);

    friend Rational operator+(Rational a, const Rational& b) { return a += b; }
    friend Rational operator-(Rational a, const Rational& b) { return a -= b; }
    friend Rational operator*(Rational a, const Rational& b) { return a *= b; }
    friend Rational operator/(Rational a, const Rational& b) { return a /= b; }

    friend bool operator==(const Rational& a, const Rational& b) = default;
    friend std::strong_ordering operator<=>(const Rational& a, const Rational& b);

    Rational abs() const { return m_num.sign() < 0 ? -*this : *this; }

private:
    // A checked 64-bit formula of (a/b, c/d) giving num/den, false on overflow.
    using SmallFormula = bool (*)(std::int64_t, std::int64_t, std::int64_t, std::int64_t, std::int64_t&, std::int64_t&);
    // Applies it while all four parts fit 64 bits; false (nothing changed) otherwise.
    bool apply_small(const Rational& other, SmallFormula formula);

    Integer m_num = 0;
    Integer m_den = 1;
};

} // namespace qtutor
