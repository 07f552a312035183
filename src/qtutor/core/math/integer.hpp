#pragma once

#include <cmath>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace qtutor {

// An integer of any size up to max_integer_digits decimal digits. Values that
// fit 64 bits (all of ordinary homework) are computed with the machine's
// integers; a result that does not fit moves to Boost.Multiprecision's cpp_int,
// and back when it fits again. The big representation lives only in
// integer.cpp, so this header (and core) needs nothing but the standard library.
// Beyond max_integer_digits an operation throws OverflowError naming the limit.
class Integer {
public:
    Integer() = default;
    // Any signed machine integer (int, long, long long: int64_t is one of the last two).
    template <typename T>
        requires std::is_integral_v<T> && std::is_signed_v<T>
    Integer(T value) { assign(static_cast<std::int64_t>(value)); } // NOLINT(google-explicit-constructor): integers widen
    Integer(const Integer& other) : m_small(other.m_small), m_big(other.m_big ? copy_big(*other.m_big) : nullptr) {}
    Integer(Integer&&) noexcept = default;
    Integer& operator=(const Integer& other) {
        if (this != &other) {
            m_small = other.m_small;
            m_big = other.m_big ? copy_big(*other.m_big) : nullptr;
        }
        return *this;
    }
    Integer& operator=(Integer&&) noexcept = default;
    ~Integer() = default;

    // Decimal digits, optionally after a '-' (the caller has checked the
    // characters); throws OverflowError beyond the digit limit.
    static Integer from_decimal(std::string_view digits);
    // 10^exponent.
    static Integer power_of_ten(int exponent);

    // The value as an int64 when it has one. INT64_MIN counts as "does not fit",
    // so every small value can be negated.
    bool is_small() const { return !m_big; }
    std::optional<std::int64_t> to_int64() const {
        if (m_big) return std::nullopt;
        return m_small;
    }

    // The value when is_small() (the fast paths of Rational and Exact test that first).
    std::int64_t small_value() const { return m_small; }

    int sign() const { return m_big ? big_sign() : (m_small > 0) - (m_small < 0); }
    bool is_zero() const { return !m_big && m_small == 0; }
    bool is_one() const { return !m_big && m_small == 1; }
    bool is_even() const { return m_big ? big_is_even() : m_small % 2 == 0; }
    std::string to_string() const;
    long double to_long_double() const;
    // |value| mod m for 0 < m < 2^32, without a big temporary (trial division).
    std::uint32_t remainder_of_magnitude(std::uint32_t m) const;
    // Number of bits of |value| (0 for 0).
    std::size_t bit_length() const;
    // Number of decimal digits of |value| (1 for 0).
    std::size_t digit_count() const;

    Integer operator-() const {
        if (m_big) return big_negated();
        Integer r;
        r.m_small = -m_small; // safe: INT64_MIN is never small
        return r;
    }
    Integer abs() const { return sign() < 0 ? -*this : *this; }
    Integer& operator+=(const Integer& other);
    Integer& operator-=(const Integer& other);
    Integer& operator*=(const Integer& other);
    // Truncating division and remainder (C++'s rules); throws MathError for zero.
    Integer& operator/=(const Integer& other);
    Integer& operator%=(const Integer& other);

    friend Integer operator+(Integer a, const Integer& b) { return a += b; }
    friend Integer operator-(Integer a, const Integer& b) { return a -= b; }
    friend Integer operator*(Integer a, const Integer& b) { return a *= b; }
    friend Integer operator/(Integer a, const Integer& b) { return a /= b; }
    friend Integer operator%(Integer a, const Integer& b) { return a %= b; }

    friend bool operator==(const Integer& a, const Integer& b) {
        if (!a.m_big && !b.m_big) return a.m_small == b.m_small;
        return compare_big(a, b) == 0;
    }
    friend std::strong_ordering operator<=>(const Integer& a, const Integer& b) {
        if (!a.m_big && !b.m_big) return a.m_small <=> b.m_small;
        return compare_big(a, b) <=> 0;
    }

    // gcd of the absolute values; gcd(0, 0) = 0.
    friend Integer gcd(const Integer& a, const Integer& b) {
        if (!a.m_big && !b.m_big) return Integer(small_gcd(a.m_small, b.m_small));
        return big_gcd(a, b);
    }
    // ⌊√n⌋ for n ≥ 0.
    friend Integer isqrt(const Integer& n);

    struct Big; // cpp_int, defined in integer.cpp
    struct BigDeleter {
        void operator()(Big* big) const;
    };
    // The big representation, or null while the value fits 64 bits (for integer.cpp).
    const Big* big() const { return m_big.get(); }

private:
    static constexpr std::int64_t min_small = std::numeric_limits<std::int64_t>::min() + 1;
    void assign(std::int64_t value) {
        if (value >= min_small) {
            m_small = value;
            m_big.reset();
        } else {
            assign_big(value);
        }
    }
    // Euclid on the magnitudes; no overflow, as INT64_MIN is never small.
    static std::int64_t small_gcd(std::int64_t a, std::int64_t b) {
        std::uint64_t x = a < 0 ? static_cast<std::uint64_t>(-a) : static_cast<std::uint64_t>(a);
        std::uint64_t y = b < 0 ? static_cast<std::uint64_t>(-b) : static_cast<std::uint64_t>(b);
        while (y != 0) {
            const std::uint64_t t = x % y;
            x = y;
            y = t;
        }
        return static_cast<std::int64_t>(x);
    }
    void assign_big(std::int64_t value);
    int big_sign() const;
    bool big_is_even() const;
    Integer big_negated() const;
    static Integer big_gcd(const Integer& a, const Integer& b);
    static std::unique_ptr<Big, BigDeleter> copy_big(const Big& big);
    static int compare_big(const Integer& a, const Integer& b);
    // Slow paths: the operation on cpp_int values, normalised back.
    void add_big(const Integer& other, bool subtract);
    void multiply_big(const Integer& other);
    Integer& divide(const Integer& other, bool remainder);
    void divide_big(const Integer& other, bool remainder);

    std::int64_t m_small = 0;   // the value when m_big is null
    std::unique_ptr<Big, BigDeleter> m_big; // only for values outside [min_small, INT64_MAX]
};

// The ratio a/b as a long double, also when a and b are each beyond its range.
long double big_ratio_to_long_double(const Integer& a, const Integer& b);
inline long double ratio_to_long_double(const Integer& a, const Integer& b) {
    if (a.is_small() && b.is_small()) return static_cast<long double>(a.small_value()) / static_cast<long double>(b.small_value());
    return big_ratio_to_long_double(a, b);
}
// √n as a long double for n ≥ 0, also when n is beyond its range.
long double big_sqrt_to_long_double(const Integer& n);
inline long double sqrt_to_long_double(const Integer& n) {
    if (n.is_small()) return std::sqrt(static_cast<long double>(n.small_value()));
    return big_sqrt_to_long_double(n);
}

// The largest number of decimal digits an Integer may have: far beyond any
// homework, small enough that one operation never takes noticeable time.
inline constexpr std::size_t max_integer_digits = 10'000;

inline Integer& Integer::operator+=(const Integer& other) {
    std::int64_t r;
    if (!m_big && !other.m_big && !__builtin_add_overflow(m_small, other.m_small, &r) && r >= min_small) {
        m_small = r;
        return *this;
    }
    add_big(other, false);
    return *this;
}

inline Integer& Integer::operator-=(const Integer& other) {
    std::int64_t r;
    if (!m_big && !other.m_big && !__builtin_sub_overflow(m_small, other.m_small, &r) && r >= min_small) {
        m_small = r;
        return *this;
    }
    add_big(other, true);
    return *this;
}

inline Integer& Integer::operator*=(const Integer& other) {
    std::int64_t r;
    if (!m_big && !other.m_big && !__builtin_mul_overflow(m_small, other.m_small, &r) && r >= min_small) {
        m_small = r;
        return *this;
    }
    multiply_big(other);
    return *this;
}

inline Integer& Integer::operator/=(const Integer& other) { return divide(other, false); }
inline Integer& Integer::operator%=(const Integer& other) { return divide(other, true); }

// Division by a small nonzero value stays small (INT64_MIN is never small, so
// no quotient overflows); zero and big operands take the slow path, which throws
// MathError for zero.
inline Integer& Integer::divide(const Integer& other, bool remainder) {
    if (!m_big && !other.m_big && other.m_small != 0) {
        m_small = remainder ? m_small % other.m_small : m_small / other.m_small;
        return *this;
    }
    divide_big(other, remainder);
    return *this;
}

} // namespace qtutor
