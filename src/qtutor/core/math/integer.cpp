#include "qtutor/core/math/integer.hpp"

#include <cmath>
#include <numeric>

#include <boost/multiprecision/cpp_int.hpp>

#include "qtutor/core/base/errors.hpp"

namespace qtutor {

using BigInt = boost::multiprecision::cpp_int;

struct Integer::Big {
    BigInt value;
};

void Integer::BigDeleter::operator()(Big* big) const { delete big; }

namespace {

// 10^10000 has 33,220 bits; the check by bit count is cheap and exact enough
// (it errs by at most one digit towards allowing).
constexpr std::size_t max_integer_bits = 33'220;

BigInt to_big(const Integer& n) { return n.big() ? n.big()->value : BigInt(*n.to_int64()); }

BigInt magnitude(const BigInt& v) { return v.sign() < 0 ? BigInt(-v) : v; }

} // namespace

std::unique_ptr<Integer::Big, Integer::BigDeleter> Integer::copy_big(const Big& big) {
    return std::unique_ptr<Big, BigDeleter>(new Big{big.value});
}

void Integer::assign_big(std::int64_t value) {
    m_small = 0;
    m_big.reset(new Big{BigInt(value)});
}

// Every big result passes here: back to 64 bits when it fits, refused beyond the limit.
static void normalise(BigInt&& value, std::int64_t& small, std::unique_ptr<Integer::Big, Integer::BigDeleter>& big) {
    if (value >= std::numeric_limits<std::int64_t>::min() + 1 && value <= std::numeric_limits<std::int64_t>::max()) {
        small = static_cast<std::int64_t>(value);
        big.reset();
        return;
    }
    if (boost::multiprecision::msb(magnitude(value)) >= max_integer_bits) {
        throw OverflowError("number too large: more than " + std::to_string(max_integer_digits) + " digits");
    }
    small = 0;
    if (big) {
        big->value = std::move(value);
    } else {
        big.reset(new Integer::Big{std::move(value)});
    }
}

// At least one operand is big; cpp_int compares with an int64 in place, so nothing is copied.
int Integer::compare_big(const Integer& a, const Integer& b) {
    const int order = a.m_big ? (b.m_big ? a.m_big->value.compare(b.m_big->value) : a.m_big->value.compare(b.m_small))
                              : -b.m_big->value.compare(a.m_small);
    return (order > 0) - (order < 0);
}

void Integer::add_big(const Integer& other, bool subtract) {
    BigInt x = to_big(*this);
    const BigInt y = to_big(other);
    if (subtract) {
        x -= y;
    } else {
        x += y;
    }
    normalise(std::move(x), m_small, m_big);
}

void Integer::multiply_big(const Integer& other) {
    // Refuse before computing: the product of an a-bit and a b-bit number has at least a+b-1 bits.
    if (!is_zero() && !other.is_zero()) {
        const std::size_t bits = (m_big ? boost::multiprecision::msb(magnitude(m_big->value)) : 0) +
                                 (other.m_big ? boost::multiprecision::msb(magnitude(other.m_big->value)) : 0);
        if (bits > max_integer_bits) {
            throw OverflowError("number too large: more than " + std::to_string(max_integer_digits) + " digits");
        }
    }
    BigInt x = to_big(*this);
    x *= to_big(other);
    normalise(std::move(x), m_small, m_big);
}

void Integer::divide_big(const Integer& other, bool remainder) {
    if (other.is_zero()) throw MathError("division by zero");
    BigInt x = to_big(*this);
    const BigInt y = to_big(other);
    if (remainder) {
        x %= y;
    } else {
        x /= y;
    }
    normalise(std::move(x), m_small, m_big);
}

Integer Integer::from_decimal(std::string_view digits) {
    const bool negative = !digits.empty() && digits.front() == '-';
    if (negative) digits.remove_prefix(1);
    while (digits.size() > 1 && digits.front() == '0') digits.remove_prefix(1);
    if (digits.size() > max_integer_digits) {
        throw OverflowError("number too large: more than " + std::to_string(max_integer_digits) + " digits");
    }
    Integer result;
    if (digits.size() <= 18) {
        std::int64_t value = 0;
        for (const char c : digits) value = value * 10 + (c - '0');
        result.assign(negative ? -value : value);
        return result;
    }
    BigInt value{std::string(digits)};
    if (negative) value = BigInt(-value);
    normalise(std::move(value), result.m_small, result.m_big);
    return result;
}

Integer Integer::power_of_ten(int exponent) {
    if (exponent < 0) throw MathError("negative power of ten");
    if (static_cast<std::size_t>(exponent) >= max_integer_digits) {
        throw OverflowError("number too large: more than " + std::to_string(max_integer_digits) + " digits");
    }
    Integer result;
    normalise(BigInt(boost::multiprecision::pow(BigInt(10), static_cast<unsigned>(exponent))), result.m_small, result.m_big);
    return result;
}

int Integer::big_sign() const { return m_big->value.sign(); }

bool Integer::big_is_even() const { return !boost::multiprecision::bit_test(m_big->value, 0); }

std::string Integer::to_string() const {
    if (!m_big) return std::to_string(m_small);
    return m_big->value.str();
}

long double Integer::to_long_double() const {
    if (!m_big) return static_cast<long double>(m_small);
    return m_big->value.convert_to<long double>();
}

std::uint32_t Integer::remainder_of_magnitude(std::uint32_t m) const {
    if (!m_big) {
        const auto magnitude = m_small < 0 ? static_cast<std::uint64_t>(-m_small) : static_cast<std::uint64_t>(m_small);
        return static_cast<std::uint32_t>(magnitude % m);
    }
    return static_cast<std::uint32_t>(boost::multiprecision::integer_modulus(m_big->value, m));
}

std::size_t Integer::bit_length() const {
    if (!m_big) {
        std::uint64_t v = m_small < 0 ? static_cast<std::uint64_t>(-m_small) : static_cast<std::uint64_t>(m_small);
        std::size_t bits = 0;
        while (v != 0) {
            v >>= 1;
            ++bits;
        }
        return bits;
    }
    return boost::multiprecision::msb(magnitude(m_big->value)) + 1;
}

std::size_t Integer::digit_count() const {
    if (!m_big) {
        std::uint64_t v = m_small < 0 ? static_cast<std::uint64_t>(-m_small) : static_cast<std::uint64_t>(m_small);
        std::size_t count = 1;
        while (v >= 10) {
            v /= 10;
            ++count;
        }
        return count;
    }
    return magnitude(m_big->value).str().size();
}

Integer Integer::big_negated() const {
    Integer r;
    normalise(BigInt(-m_big->value), r.m_small, r.m_big);
    return r;
}

Integer Integer::big_gcd(const Integer& a, const Integer& b) {
    Integer r;
    normalise(BigInt(boost::multiprecision::gcd(to_big(a), to_big(b))), r.m_small, r.m_big);
    return r;
}

Integer isqrt(const Integer& n) {
    if (n.sign() < 0) throw MathError("square root of a negative number");
    if (!n.m_big) {
        // Exact integer square root for 0 ≤ n < 2^63, corrected after the floating-point guess.
        __extension__ using Int128 = __int128;
        const std::int64_t v = n.m_small;
        auto r = static_cast<std::int64_t>(std::sqrt(static_cast<long double>(v)));
        while (r > 0 && static_cast<Int128>(r) * r > v) --r;
        while (static_cast<Int128>(r + 1) * (r + 1) <= v) ++r;
        return Integer(r);
    }
    Integer r;
    normalise(BigInt(boost::multiprecision::sqrt(n.m_big->value)), r.m_small, r.m_big);
    return r;
}

namespace {

// |n| ≈ mantissa · 2^exponent with the mantissa's 64 leading bits.
void scaled(const Integer& n, long double& mantissa, long& exponent) {
    const Integer::Big* big = n.big();
    if (!big) {
        mantissa = static_cast<long double>(n.to_int64().value_or(0));
        exponent = 0;
        return;
    }
    const BigInt size = magnitude(big->value);
    const std::size_t bits = boost::multiprecision::msb(size) + 1;
    const std::size_t shift = bits > 64 ? bits - 64 : 0;
    mantissa = static_cast<long double>(static_cast<std::uint64_t>(BigInt(size >> shift)));
    if (big->value.sign() < 0) mantissa = -mantissa;
    exponent = static_cast<long>(shift);
}

} // namespace

long double big_ratio_to_long_double(const Integer& a, const Integer& b) {
    long double ma;
    long double mb;
    long ea;
    long eb;
    scaled(a, ma, ea);
    scaled(b, mb, eb);
    return std::ldexp(ma / mb, static_cast<int>(ea - eb));
}

long double big_sqrt_to_long_double(const Integer& n) {
    long double m;
    long e;
    scaled(n, m, e);
    if (e % 2 != 0) {
        m *= 2;
        --e;
    }
    return std::ldexp(std::sqrt(m), static_cast<int>(e / 2));
}

} // namespace qtutor
