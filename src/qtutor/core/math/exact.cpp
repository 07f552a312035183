#include "qtutor/core/math/exact.hpp"

#include <algorithm>
#include <cmath>

#include "qtutor/core/base/checked_int.hpp"
#include "qtutor/core/base/errors.hpp"

namespace qtutor {

namespace {

// Exact integer square root for 0 ≤ n < 2^63.
std::int64_t isqrt(std::int64_t n) {
    auto r = static_cast<std::int64_t>(std::sqrt(static_cast<long double>(n)));
    while (r > 0 && static_cast<Int128>(r) * r > n) --r;
    while (static_cast<Int128>(r + 1) * (r + 1) <= n) ++r;
    return r;
}

constexpr std::int64_t max_radicand = 1'000'000'000'000; // trial division to 10^6 at most

// Smallest prime factor of n > 1 (n ≤ max_radicand, so at most 10^6 divisions).
std::int64_t smallest_prime_factor(std::int64_t n) {
    if (n % 2 == 0) return 2;
    for (std::int64_t p = 3; p <= n / p; p += 2) {
        if (n % p == 0) return p;
    }
    return n;
}

// The product √a·√b of square-free a, b as k·√s: with g = gcd(a, b),
// ab = g²·(a/g)(b/g) and (a/g)(b/g) is square-free again.
SquareFreeSplit multiply_radicands(std::int64_t a, std::int64_t b) {
    const std::int64_t g = std::gcd(a, b);
    return {g, checked_mul(a / g, b / g)};
}

// A prime dividing some radicand of the terms, or 0 when all are rational.
// Any such prime serves: each conjugate step removes the one it is given.
std::int64_t pick_prime(const std::vector<SurdTerm>& terms) {
    for (const auto& t : terms) {
        if (t.radicand > 1) return smallest_prime_factor(t.radicand);
    }
    return 0;
}

// Writes x = a + b·√p, where neither a nor b involves √p.
void split_by_prime(const Exact& x, std::int64_t p, Exact& a, Exact& b) {
    a = Exact();
    b = Exact();
    for (const auto& t : x.terms()) {
        if (t.radicand % p == 0) {
            b += Exact::sqrt_of(t.radicand / p, t.coefficient);
        } else {
            a += Exact::sqrt_of(t.radicand, t.coefficient);
        }
    }
}

} // namespace

SquareFreeSplit split_square_free(std::int64_t n) {
    if (n < 0) throw MathError("square root of a negative number");
    if (n == 0) return {0, 1};
    // Strip primes up to the cube root; what remains has at most two prime
    // factors, so it is 1, p, p·q or p², and only the last is a square.
    std::int64_t root = 1;
    std::int64_t square_free = 1;
    std::int64_t rest = n;
    for (std::int64_t p = 2; p <= rest / p / p; p += (p == 2 ? 1 : 2)) {
        int count = 0;
        while (rest % p == 0) {
            rest /= p;
            ++count;
        }
        for (int i = 0; i < count / 2; ++i) root = checked_mul(root, p);
        if (count % 2 == 1) square_free = checked_mul(square_free, p);
    }
    const std::int64_t r = isqrt(rest);
    if (r * r == rest) {
        root = checked_mul(root, r);
    } else {
        square_free = checked_mul(square_free, rest);
    }
    return {root, square_free};
}

Exact::Exact(Rational value) {
    if (!value.is_zero()) m_terms.push_back({value, 1});
}

Exact Exact::sqrt_of(std::int64_t n, Rational coefficient) {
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
    result.add_term({Rational(checked_mul(kp, g), checked_mul(kq, sq)), s});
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
    // Radicands are factored by trial division (sign, division): beyond this
    // bound that would take seconds, so the number counts as out of range.
    if (term.radicand > max_radicand) throw OverflowError("square root too large for exact arithmetic");
    auto it = std::lower_bound(m_terms.begin(), m_terms.end(), term.radicand,
                               [](const SurdTerm& t, std::int64_t r) { return t.radicand < r; });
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
    // Fast path: in long double each term is off by far less than 1e-15 of
    // its size, so a sum farther than that from zero has the sign it shows.
    long double sum = 0;
    long double magnitude = 0;
    for (const auto& t : m_terms) {
        const long double term = static_cast<long double>(t.coefficient.num()) / t.coefficient.den() *
                                 std::sqrt(static_cast<long double>(t.radicand));
        sum += term;
        magnitude += std::fabs(term);
    }
    if (std::fabs(sum) > 1e-15L * magnitude) return sum > 0 ? 1 : -1;
    // Too close to zero to trust the decimals: decide exactly.
    // x = a + b√p with a, b free of √p. When a and b disagree in sign, the
    // larger of a² and p·b² (both free of √p) decides; recursion removes one
    // prime per level, so it ends in rationals. Never zero: x is nonzero and
    // square roots of distinct square-free numbers are independent over Q.
    const std::int64_t p = pick_prime(m_terms);
    Exact a;
    Exact b;
    split_by_prime(*this, p, a, b);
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
        sum += static_cast<long double>(t.coefficient.num()) / t.coefficient.den() *
               std::sqrt(static_cast<long double>(t.radicand));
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
            product.add_term({a.coefficient * b.coefficient * Rational(k), s});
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
        const std::int64_t p = pick_prime(divisor.m_terms);
        Exact a;
        Exact b;
        split_by_prime(divisor, p, a, b);
        const Exact conjugate = a - b * sqrt_of(p);
        numerator *= conjugate;
        divisor *= conjugate;
    }
    const Rational d = divisor.rational();
    for (auto& t : numerator.m_terms) t.coefficient /= d;
    *this = std::move(numerator);
    return *this;
}

} // namespace qtutor
