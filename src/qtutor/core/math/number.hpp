#pragma once

#include "qtutor/core/math/exact.hpp"

namespace qtutor {

// A real number as qtutor computes with it: exact (Σ r·√s) whenever the
// chapter's methods allow, otherwise a decimal approximation (cos 25°,
// acos 0.3). Arithmetic stays exact while both sides are exact; once an
// approximate value is involved the result is approximate, except that an
// exact zero factor gives an exact zero.
class Number {
public:
    Number() = default;
    Number(Exact value) : m_exact(true), m_value(std::move(value)) {} // NOLINT(google-explicit-constructor)
    Number(Rational value) : Number(Exact(value)) {}                   // NOLINT(google-explicit-constructor)
    Number(const Integer& value) : Number(Rational(value)) {}          // NOLINT(google-explicit-constructor)
    Number(std::int64_t value) : Number(Exact(value)) {}               // NOLINT(google-explicit-constructor)
    Number(int value) : Number(Exact(value)) {}                        // NOLINT(google-explicit-constructor)

    // A value with no exact form; throws MathError when not finite.
    static Number approximate(double value);

    bool is_exact() const { return m_exact; }
    // The exact value; only valid when is_exact().
    const Exact& exact() const { return m_value; }
    double to_double() const { return m_exact ? m_value.to_double() : m_approx; }

    // Exact numbers: exact tests. Approximate ones: |x| < 1e-12 counts as zero.
    bool is_zero() const;
    int sign() const;

    Number operator-() const;
    friend Number operator+(const Number& a, const Number& b);
    friend Number operator-(const Number& a, const Number& b);
    friend Number operator*(const Number& a, const Number& b);
    // Throws MathError on division by (exact or approximate) zero.
    friend Number operator/(const Number& a, const Number& b);
    Number& operator+=(const Number& b) { return *this = *this + b; }
    Number& operator-=(const Number& b) { return *this = *this - b; }
    Number& operator*=(const Number& b) { return *this = *this * b; }
    Number& operator/=(const Number& b) { return *this = *this / b; }

    // Exact values compare exactly; otherwise the doubles agree to 1e-9 (relative).
    friend bool operator==(const Number& a, const Number& b);

    // √x: exact when x is an exact rational, approximate otherwise. Throws MathError for x < 0.
    Number sqrt() const;
    Number abs() const { return sign() < 0 ? -*this : *this; }

private:
    bool m_exact = true;
    Exact m_value;
    double m_approx = 0.0;
};

} // namespace qtutor
