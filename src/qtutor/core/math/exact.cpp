#include "qtutor/core/math/exact.hpp"

#include <algorithm>
#include <cmath>

#include "qtutor/core/base/errors.hpp"

namespace qtutor {

namespace {

// The product √a·√b of square-free a, b as k·√s: with g = gcd(a, b),
// ab = g²·(a/g)(b/g) and (a/g)(b/g) is square-free again.
SquareFreeSplit multiply_radicands(const Integer& a, const Integer& b) {
    if (a.is_one()) return {1, b};
    if (b.is_one()) return {1, a};
    const Integer g = gcd(a, b);
    return {g, (a / g) * (b / g)};
}

// A square-free f > 1 such that every radicand of the terms is either
// divisible by f or prime to it, or 0 when all terms are rational. Then
// x = a + b·√f with a, b free of √f, and √f is not in the field of a's and
// b's roots, so each conjugate step removes √f. The first radicand, refined by
// gcds with the others, is such an f: no factoring needed.
Integer pick_factor(const std::vector<SurdTerm>& terms) {
    Integer f = 0;
    for (const auto& t : terms) {
        if (!t.radicand.is_one()) {
            f = t.radicand;
            break;
        }
    }
    if (f.is_zero()) return f;
    for (bool refined = true; refined;) {
        refined = false;
        for (const auto& t : terms) {
            const Integer g = gcd(t.radicand, f);
            if (!g.is_one() && g != f) {
                f = g;
                refined = true;
            }
        }
    }
    return f;
}

} // namespace

namespace {

// split_square_free for n that fits 64 bits, in machine integers: the cube root
// of n is at most about 2·10^6, and every step fits.
SquareFreeSplit split_small(std::int64_t n) {
    std::int64_t root = 1;
    std::int64_t square_free = 1;
    std::int64_t rest = n;
    for (std::int64_t p = 2; p <= rest / p / p; p += (p == 2 ? 1 : 2)) {
        int count = 0;
        while (rest % p == 0) {
            rest /= p;
            ++count;
        }
        for (int i = 0; i < count / 2; ++i) root *= p;
        if (count % 2 == 1) square_free *= p;
    }
    const Integer r = isqrt(Integer(rest));
    if (r * r == Integer(rest)) return {Integer(root) * r, Integer(square_free)};
    return {Integer(root), Integer(square_free) * Integer(rest)};
}

} // namespace

SquareFreeSplit split_square_free(const Integer& n) {
    if (n.sign() < 0) throw MathError("square root of a negative number");
    if (n.is_zero()) return {0, 1};
    if (n.is_one()) return {1, 1};
    if (n.is_small()) return split_small(n.small_value());
    // Strip primes up to the cube root (at most the bound); when the cube root
    // was reached, what remains has at most two prime factors, so it is 1, p,
    // p·q or p², and only the last is a square.
    Integer root = 1;
    Integer square_free = 1;
    Integer rest = n;
    const auto strip = [&](std::int64_t p) {
        int count = 0;
        while ((rest % Integer(p)).is_zero()) {
            rest /= Integer(p);
            ++count;
        }
        for (int i = 0; i < count / 2; ++i) root *= Integer(p);
        if (count % 2 == 1) square_free *= Integer(p);
    };
    // Each candidate divisor costs a pass over n's digits: a bound that shrinks as n
    // grows keeps a 10,000-digit radicand to a fraction of a second (10^6 up to ~180 digits).
    const std::int64_t bound =
        std::clamp<std::int64_t>(600'000'000 / static_cast<std::int64_t>(n.bit_length()), 1'000, trial_division_bound);
    for (std::int64_t p = 2; p <= bound; p += (p == 2 ? 1 : 2)) {
        if (auto small = rest.to_int64()) {
            if (p > *small / p / p) break;
            if (*small % p == 0) strip(p);
        } else if (rest.remainder_of_magnitude(static_cast<std::uint32_t>(p)) == 0) {
            strip(p);
        }
    }
    const Integer r = isqrt(rest);
    if (r * r == rest) {
        root *= r;
    } else {
        square_free *= rest;
    }
    return {root, square_free};
}

void Exact::split_by_factor(const Integer& f, Exact& a, Exact& b) const {
    a = Exact();
    b = Exact();
    for (const auto& t : m_terms) {
        // r/f divides a square-free r, so it is square-free: no factoring.
        if ((t.radicand % f).is_zero()) {
            b.add_term({t.coefficient, t.radicand / f});
        } else {
            a.add_term(t);
        }
    }
}

Exact Exact::square_free_root(const Integer& f) {
    Exact result;
    result.add_term({1, f});
    return result;
}

Exact::Exact(Rational value) {
    if (!value.is_zero()) m_terms.push_back({value, 1});
}

Exact Exact::sqrt_of(const Integer& n, Rational coefficient) {
    const auto [root, radicand] = split_square_free(n);
    Exact result;
    result.add_term({coefficient * Rational(root), radicand});
    return result;
}

Exact Exact::sqrt_of(const Rational& r) {
    if (r.sign() < 0) throw MathError("square root of a negative number");
    const auto [kp, sp] = split_square_free(r.num());
    const auto [kq, sq] = split_square_free(r.den());
    const auto [g, s] = multiply_radicands(sp, sq);
    Exact result;
    result.add_term({Rational(kp * g, kq * sq), s});
    return result;
}

Rational Exact::rational() const {
    if (m_terms.empty()) return Rational(0);
    return m_terms.front().coefficient;
}

std::optional<Exact> Exact::sqrt() const {
    if (!is_rational() || sign() < 0) return std::nullopt;
    return sqrt_of(rational());
}

void Exact::add_term(const SurdTerm& term) {
    if (term.coefficient.is_zero()) return;
    auto it = std::lower_bound(m_terms.begin(), m_terms.end(), term.radicand,
                               [](const SurdTerm& t, const Integer& r) { return t.radicand < r; });
    if (it != m_terms.end() && it->radicand == term.radicand) {
        it->coefficient += term.coefficient;
        if (it->coefficient.is_zero()) m_terms.erase(it);
    } else {
        m_terms.insert(it, term);
    }
}

int Exact::sign() const {
    if (m_terms.empty()) return 0;
    if (is_rational()) return m_terms.front().coefficient.sign();
    if (m_terms.size() == 1) return m_terms.front().coefficient.sign();
    // Fast path: in long double each term is off by far less than 1e-15 of
    // its size, so a sum farther than that from zero has the sign it shows.
    long double sum = 0;
    long double magnitude = 0;
    for (const auto& t : m_terms) {
        const long double term = t.coefficient.to_long_double() * sqrt_to_long_double(t.radicand);
        sum += term;
        magnitude += std::fabs(term);
    }
    if (std::isfinite(magnitude) && std::fabs(sum) > 1e-15L * magnitude) return sum > 0 ? 1 : -1;
    // Too close to zero to trust the decimals: decide exactly.
    // x = a + b√p with a, b free of √p. When a and b disagree in sign, the
    // larger of a² and p·b² (both free of √p) decides; recursion removes one
    // prime per level, so it ends in rationals. Never zero: x is nonzero and
    // square roots of distinct square-free numbers are independent over Q.
    const Integer p = pick_factor(m_terms);
    Exact a;
    Exact b;
    split_by_factor(p, a, b);
    const int sa = a.sign();
    const int sb = b.sign();
    if (sa == 0) return sb;
    if (sb == 0 || sa == sb) return sa;
    const int cmp = (a * a - Exact(p) * b * b).sign();
    return cmp > 0 ? sa : sb;
}

double Exact::to_double() const {
    long double sum = 0;
    for (const auto& t : m_terms) {
        sum += t.coefficient.to_long_double() * sqrt_to_long_double(t.radicand);
    }
    return static_cast<double>(sum);
}

Exact Exact::operator-() const {
    Exact r = *this;
    for (auto& t : r.m_terms) t.coefficient = -t.coefficient;
    return r;
}

Exact& Exact::operator+=(const Exact& other) {
    for (const auto& t : other.m_terms) add_term(t);
    return *this;
}

Exact& Exact::operator-=(const Exact& other) { return *this += -other; }

Exact& Exact::operator*=(const Exact& other) {
    Exact product;
    for (const auto& a : m_terms) {
        for (const auto& b : other.m_terms) {
            const auto [k, s] = multiply_radicands(a.radicand, b.radicand);
            product.add_term({k.is_one() ? a.coefficient * b.coefficient : a.coefficient * b.coefficient * Rational(k), s});
        }
    }
    *this = std::move(product);
    return *this;
}

Exact& Exact::operator/=(const Exact& other) {
    if (other.is_zero()) throw MathError("division by zero");
    // Rationalize: multiply by the conjugate a − b√p until the divisor is rational.
    Exact numerator = *this;
    Exact divisor = other;
    while (!divisor.is_rational()) {
        const Integer p = pick_factor(divisor.m_terms);
        Exact a;
        Exact b;
        divisor.split_by_factor(p, a, b);
        const Exact conjugate = a - b * square_free_root(p);
        numerator *= conjugate;
        divisor *= conjugate;
    }
    const Rational d = divisor.rational();
    for (auto& t : numerator.m_terms) t.coefficient /= d;
    *this = std::move(numerator);
    return *this;
}

// √(a + b√c) = √((a + d)/2) + sign(b)·√((a − d)/2) when d = √(a² − b²c) is rational
// (√(2 + √3) = (√6 + √2)/2); nothing when x is not of that form or does not denest.
std::optional<Exact> denested_sqrt(const Exact& x) {
    const auto& t = x.terms();
    if (t.size() != 2 || t[0].radicand != Integer(1)) return std::nullopt;
    const Rational& a = t[0].coefficient;
    const Rational& b = t[1].coefficient;
    const Exact d2 = Exact(a * a - b * b * Rational(t[1].radicand));
    if (d2.sign() < 0) return std::nullopt;
    const std::optional<Exact> d = d2.sqrt();
    if (!d || !d->is_rational()) return std::nullopt;
    const Rational high = (a + d->rational()) / Rational(2);
    const Rational low = (a - d->rational()) / Rational(2);
    if (high.sign() < 0 || low.sign() < 0) return std::nullopt;
    const Exact second = Exact::sqrt_of(low);
    return Exact::sqrt_of(high) + (b.sign() < 0 ? -second : second);
}

} // namespace qtutor
