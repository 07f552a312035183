#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "qtutor/core/math/rational.hpp"

namespace qtutor {

// One term r·√s of an exact number: a nonzero rational coefficient and a
// square-free radicand s ≥ 1 (s = 1 is the rational part).
struct SurdTerm {
    Rational coefficient;
    Integer radicand = 1;

    friend bool operator==(const SurdTerm&, const SurdTerm&) = default;
};

// An exact real number Σ rᵢ·√sᵢ: rational rᵢ, distinct square-free sᵢ, kept
// canonical (sorted by radicand, no zero terms), so equality is structural and
// zero is the empty sum. Closed under + − × ÷; every operation is exact or
// throws OverflowError (beyond Integer's digit limit); division by zero throws
// MathError. Radicands are made square-free by trial division up to a bound
// (split_square_free); a large factor that survives it is kept as it is.
class Exact {
public:
    Exact() = default;
    Exact(Rational value); // NOLINT(google-explicit-constructor)
    Exact(std::int64_t value) : Exact(Rational(value)) {} // NOLINT(google-explicit-constructor)

    // r·√n for any n ≥ 0; n is reduced (√8 = 2√2). Throws MathError for n < 0.
    static Exact sqrt_of(const Integer& n, Rational coefficient = 1);
    static Exact sqrt_of(std::int64_t n, Rational coefficient = 1) { return sqrt_of(Integer(n), std::move(coefficient)); }
    // √r for a rational r ≥ 0, in the form (a/b)√s.
    static Exact sqrt_of(const Rational& r);

    const std::vector<SurdTerm>& terms() const { return m_terms; }
    bool is_zero() const { return m_terms.empty(); }
    bool is_rational() const { return m_terms.empty() || (m_terms.size() == 1 && m_terms[0].radicand == 1); }
    // The value as a Rational; only valid when is_rational().
    Rational rational() const;
    // The square root when this is a rational ≥ 0 (always exact then), else nothing.
    std::optional<Exact> sqrt() const;

    // Exact sign: −1, 0 or +1 (no floating point involved).
    int sign() const;
    double to_double() const;

    Exact operator-() const;
    Exact& operator+=(const Exact& other);
    Exact& operator-=(const Exact& other);
    Exact& operator*=(const Exact& other);
    Exact& operator/=(const Exact& other);

    friend Exact operator+(Exact a, const Exact& b) { return a += b; }
    friend Exact operator-(Exact a, const Exact& b) { return a -= b; }
    friend Exact operator*(Exact a, const Exact& b) { return a *= b; }
    friend Exact operator/(Exact a, const Exact& b) { return a /= b; }

    friend bool operator==(const Exact&, const Exact&) = default;
    friend bool operator<(const Exact& a, const Exact& b) { return (a - b).sign() < 0; }
    friend bool operator>(const Exact& a, const Exact& b) { return b < a; }
    friend bool operator<=(const Exact& a, const Exact& b) { return !(b < a); }
    friend bool operator>=(const Exact& a, const Exact& b) { return !(a < b); }

    Exact abs() const { return sign() < 0 ? -*this : *this; }

private:
    void add_term(const SurdTerm& term);
    // x = a + b·√f with a, b free of √f, for f as pick_factor (exact.cpp) chooses it.
    void split_by_factor(const Integer& f, Exact& a, Exact& b) const;
    // √f for a square-free f, without factoring it again.
    static Exact square_free_root(const Integer& f);
    std::vector<SurdTerm> m_terms;
};

// n = k²·s; returns {k, s}. Throws MathError for n < 0. s is square-free
// whenever n < 10^18 (trial division to the cube root); above that, primes up to
// trial_division_bound (less for n of more than ~180 digits, so that the work
// stays bounded) are divided out and the rest is kept whole unless it is a
// perfect square (a square of a prime beyond the bound is then left inside s).
struct SquareFreeSplit {
    Integer root;      // k
    Integer radicand;  // s
};
SquareFreeSplit split_square_free(const Integer& n);
inline constexpr std::int64_t trial_division_bound = 1'000'000;

// √x for a nested root a + b√c that denests: √((a + d)/2) + sign(b)·√((a − d)/2) when
// d = √(a² − b²c) is rational (√(2 + √3) = (√6 + √2)/2); nothing when x is not of that
// form or does not denest. (Exact::sqrt takes the rationals.)
std::optional<Exact> denested_sqrt(const Exact& x);

} // namespace qtutor
