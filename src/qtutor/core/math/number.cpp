#include "qtutor/core/math/number.hpp"

#include <algorithm>
#include <cmath>

#include "qtutor/core/base/errors.hpp"

namespace qtutor {

namespace {
constexpr double zero_tolerance = 1e-12;
}

Number Number::approximate(double value) {
    if (!std::isfinite(value)) throw MathError("the result is not a finite number");
    Number n;
    n.m_exact = false;
    n.m_approx = value;
    return n;
}

bool Number::is_zero() const { return m_exact ? m_value.is_zero() : std::fabs(m_approx) < zero_tolerance; }

int Number::sign() const {
    if (m_exact) return m_value.sign();
    if (is_zero()) return 0;
    return m_approx > 0 ? 1 : -1;
}

Number Number::operator-() const { return m_exact ? Number(-m_value) : approximate(-m_approx); }

Number operator+(const Number& a, const Number& b) {
    if (a.m_exact && b.m_exact) return a.m_value + b.m_value;
    return Number::approximate(a.to_double() + b.to_double());
}

Number operator-(const Number& a, const Number& b) {
    if (a.m_exact && b.m_exact) return a.m_value - b.m_value;
    return Number::approximate(a.to_double() - b.to_double());
}

Number operator*(const Number& a, const Number& b) {
    if (a.m_exact && b.m_exact) return a.m_value * b.m_value;
    // An exact zero annihilates: 0 · cos 25° is exactly 0, not 0.0000.
    if ((a.m_exact && a.m_value.is_zero()) || (b.m_exact && b.m_value.is_zero())) return Number(0);
    return Number::approximate(a.to_double() * b.to_double());
}

Number operator/(const Number& a, const Number& b) {
    if (b.is_zero()) throw MathError("division by zero");
    if (a.m_exact && b.m_exact) return a.m_value / b.m_value;
    if (a.m_exact && a.m_value.is_zero()) return Number(0);
    return Number::approximate(a.to_double() / b.to_double());
}

bool operator==(const Number& a, const Number& b) {
    if (a.m_exact && b.m_exact) return a.m_value == b.m_value;
    const double x = a.to_double();
    const double y = b.to_double();
    return std::fabs(x - y) <= 1e-9 * std::max({1.0, std::fabs(x), std::fabs(y)});
}

Number Number::sqrt() const {
    if (sign() < 0) throw MathError("square root of a negative number");
    if (m_exact) {
        if (auto root = m_value.sqrt()) return *root;
    }
    return approximate(std::sqrt(to_double()));
}

} // namespace qtutor
