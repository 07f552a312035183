#pragma once

#include <compare>
#include <cstdint>

namespace qtutor {

// An exact fraction num/den in lowest terms with den > 0. Every operation
// either gives the exact result or throws OverflowError (never wraps);
// division by zero throws MathError.
class Rational {
public:
    constexpr Rational() = default;
    Rational(std::int64_t value); // NOLINT(google-explicit-constructor): integers are rationals
    Rational(std::int64_t numerator, std::int64_t denominator);

    std::int64_t num() const { return m_num; }
    std::int64_t den() const { return m_den; }

    bool is_zero() const { return m_num == 0; }
    bool is_integer() const { return m_den == 1; }
    int sign() const { return (m_num > 0) - (m_num < 0); }
    double to_double() const { return static_cast<double>(m_num) / static_cast<double>(m_den); }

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

    Rational abs() const { return m_num < 0 ? -*this : *this; }

private:
    std::int64_t m_num = 0;
    std::int64_t m_den = 1;
};

} // namespace qtutor
