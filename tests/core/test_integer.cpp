// Integer: the 64-bit fast path and the big path agree with __int128 (an
// independent wide integer) on random operands around 2^63, and the big path
// keeps the ring laws far beyond 128 bits.
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/math/integer.hpp"

using namespace qtutor;

namespace {

__extension__ using Int128 = __int128;
__extension__ using UInt128 = unsigned __int128;

std::string to_string(Int128 v) {
    if (v == 0) return "0";
    const bool negative = v < 0;
    UInt128 m = negative ? -static_cast<UInt128>(v) : static_cast<UInt128>(v);
    std::string digits;
    while (m > 0) {
        digits.insert(digits.begin(), static_cast<char>('0' + static_cast<int>(m % 10)));
        m /= 10;
    }
    return negative ? "-" + digits : digits;
}

// Mostly values near the 64-bit edge, where the fast path hands over to the big one.
std::int64_t edge_value(std::mt19937_64& engine) {
    const std::uint64_t r = engine();
    switch (r % 4) {
    case 0: return static_cast<std::int64_t>(r >> 1) * ((r & 2) ? 1 : -1);                 // anywhere
    case 1: return std::numeric_limits<std::int64_t>::max() - static_cast<std::int64_t>(r % 1000);
    case 2: return std::numeric_limits<std::int64_t>::min() + 1 + static_cast<std::int64_t>(r % 1000);
    default: return static_cast<std::int64_t>(r % 3'037'000'500) * ((r & 8) ? 1 : -1);   // squares near 2^63
    }
}

} // namespace

TEST(Integer, AgreesWithInt128AroundTheSixtyFourBitEdge) {
    std::mt19937_64 engine(7);
    for (int i = 0; i < 100'000; ++i) {
        const std::int64_t a = edge_value(engine);
        const std::int64_t b = edge_value(engine);
        const Integer x(a);
        const Integer y(b);
        ASSERT_EQ((x + y).to_string(), to_string(static_cast<Int128>(a) + b)) << a << " + " << b;
        ASSERT_EQ((x - y).to_string(), to_string(static_cast<Int128>(a) - b)) << a << " - " << b;
        ASSERT_EQ((x * y).to_string(), to_string(static_cast<Int128>(a) * b)) << a << " * " << b;
        ASSERT_EQ((x * y) <=> Integer(0), static_cast<Int128>(a) * b <=> 0);
        if (b != 0) {
            // The big product divided back: the big path's division and its return to 64 bits.
            const Integer back = x * y / y;
            ASSERT_EQ(back, x) << a << " * " << b << " / " << b;
            ASSERT_TRUE(back.is_small());
            ASSERT_EQ((x % y).to_string(), to_string(static_cast<Int128>(a) % b));
        }
        ASSERT_EQ(gcd(x * y, y), y.abs()) << a << ", " << b;
    }
}

TEST(Integer, RingLawsHoldFarBeyond128Bits) {
    std::mt19937_64 engine(8);
    for (int i = 0; i < 2'000; ++i) {
        Integer a = 1;
        Integer b = 1;
        for (int k = 0; k < 6; ++k) {
            a *= Integer(edge_value(engine));
            b *= Integer(edge_value(engine));
        }
        if (b.is_zero()) continue;
        ASSERT_EQ((a + b) - b, a);
        ASSERT_EQ(a * b / b, a);
        ASSERT_EQ((a * b) % b, Integer(0));
        ASSERT_EQ(Integer::from_decimal(a.to_string()), a);
        ASSERT_EQ(isqrt(a * a), a.abs());
        const Integer g = gcd(a, b);
        ASSERT_TRUE((a % g).is_zero());
        ASSERT_TRUE((b % g).is_zero());
        ASSERT_EQ(gcd(a / g, b / g), Integer(1));
    }
}

TEST(Integer, DigitsRoundTripAndTheLimitIsNamed) {
    const std::string fifty = "-12345678901234567890123456789012345678901234567890";
    EXPECT_EQ(Integer::from_decimal(fifty).to_string(), fifty);
    EXPECT_EQ(Integer::from_decimal("000042").to_string(), "42");
    EXPECT_EQ(Integer::power_of_ten(30).to_string(), "1" + std::string(30, '0'));
    EXPECT_EQ(Integer::power_of_ten(30).digit_count(), 31U);
    EXPECT_NO_THROW(Integer::from_decimal(std::string(10'000, '9')));
    try {
        Integer::from_decimal(std::string(10'001, '9'));
        FAIL() << "did not throw";
    } catch (const OverflowError& e) {
        EXPECT_STREQ(e.what(), "number too large: more than 10000 digits");
    }
    const Integer half = Integer::power_of_ten(5'001);
    EXPECT_THROW(half * half, OverflowError);
    EXPECT_THROW(Integer(1) / Integer(0), MathError);
}

TEST(Integer, ConversionsToLongDoubleStayFinite) {
    const Integer big = Integer::power_of_ten(6'000);
    EXPECT_NEAR(static_cast<double>(ratio_to_long_double(big * Integer(3), big)), 3.0, 1e-15);
    EXPECT_NEAR(static_cast<double>(sqrt_to_long_double(Integer::power_of_ten(40) * Integer(2))), 1.4142135623730951e20, 1e5);
    EXPECT_EQ(Integer(-7).remainder_of_magnitude(3), 1U);
    EXPECT_EQ((Integer::power_of_ten(40) + Integer(7)).remainder_of_magnitude(10), 7U);
}
