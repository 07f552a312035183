#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/math/number.hpp"
#include "qtutor/core/math/rational.hpp"
#include "qtutor/core/math/trig.hpp"

using namespace qtutor;

namespace {
Exact root(std::int64_t n, Rational c = 1) { return Exact::sqrt_of(n, c); }
} // namespace

TEST(Rational, ReducesAndKeepsSignInNumerator) {
    const Rational r(2, -10);
    EXPECT_EQ(r.num(), -1);
    EXPECT_EQ(r.den(), 5);
    EXPECT_EQ(Rational(1, 3) + Rational(1, 6), Rational(1, 2));
    EXPECT_EQ(Rational(2, 3) * Rational(9, 4), Rational(3, 2));
    EXPECT_EQ(Rational(1, 2) / Rational(-1, 4), Rational(-2));
    EXPECT_LT(Rational(1, 3), Rational(1, 2));
}

TEST(Rational, BeyondSixtyFourBitsStaysExact) {
    const Rational big(std::numeric_limits<std::int64_t>::max());
    EXPECT_EQ((big + Rational(1)).num().to_string(), "9223372036854775808");
    EXPECT_EQ((big * Rational(2)).num().to_string(), "18446744073709551614");
    EXPECT_EQ(big * Rational(2) / Rational(2), big);
    EXPECT_TRUE((big * Rational(2) / Rational(2)).num().is_small()); // back on the fast path
    EXPECT_EQ(Rational(std::numeric_limits<std::int64_t>::min()).num().to_string(), "-9223372036854775808");
    EXPECT_EQ(Rational(1, 3) + Rational(1, big.num() * big.num()),
              Rational(big.num() * big.num() + 3, big.num() * big.num() * 3));
    EXPECT_LT(Rational(1, big.num() * big.num()), Rational(1, big.num() * big.num() - 1));
    EXPECT_NEAR(Rational(big.num() * big.num() * 3, big.num() * big.num()).to_double(), 3.0, 1e-15);
    // Cross-cancelling keeps intermediates as small as the result.
    EXPECT_EQ(Rational(std::numeric_limits<std::int64_t>::max(), 3) * Rational(3, std::numeric_limits<std::int64_t>::max()),
              Rational(1));
}

TEST(Rational, DivisionByZeroIsAMathError) {
    EXPECT_THROW(Rational(1, 0), MathError);
    EXPECT_THROW(Rational(1) / Rational(0), MathError);
}

TEST(SquareFree, SplitsOutTheLargestSquare) {
    EXPECT_EQ(split_square_free(8).root, 2);
    EXPECT_EQ(split_square_free(8).radicand, 2);
    EXPECT_EQ(split_square_free(72).root, 6);
    EXPECT_EQ(split_square_free(72).radicand, 2);
    EXPECT_EQ(split_square_free(9).radicand, 1);
    // A square of a prime above the cube-root bound: 1000003² .
    const auto big = split_square_free(1000003LL * 1000003LL);
    EXPECT_EQ(big.root, 1000003);
    EXPECT_EQ(big.radicand, 1);
    const auto product = split_square_free(1000003LL * 1000033LL);
    EXPECT_EQ(product.root, 1);
    EXPECT_EQ(product.radicand, 1000003LL * 1000033LL);
    EXPECT_THROW(split_square_free(-4), MathError);
}

TEST(Exact, RootsAreSimplified) {
    EXPECT_EQ(root(8), root(2, 2));
    EXPECT_EQ(root(9), Exact(3));
    EXPECT_EQ(Exact::sqrt_of(Rational(1, 2)), root(2, Rational(1, 2)));
    EXPECT_EQ(Exact::sqrt_of(Rational(3, 4)), root(3, Rational(1, 2)));
    EXPECT_EQ(*Exact(Rational(14)).sqrt(), root(14));
}

TEST(Exact, CanonicalFormMakesEqualityStructural) {
    const Exact a = root(6, Rational(1, 4)) + root(2, Rational(1, 4));
    const Exact b = root(2, Rational(1, 4)) + root(6, Rational(1, 4));
    EXPECT_EQ(a, b);
    ASSERT_EQ(a.terms().size(), 2U);
    EXPECT_EQ(a.terms()[0].radicand, 2);
    EXPECT_TRUE((a - b).is_zero());
    EXPECT_TRUE((a - b).terms().empty());
}

TEST(Exact, ProductsOfRootsCombine) {
    EXPECT_EQ(root(2) * root(2), Exact(2));
    EXPECT_EQ(root(2) * root(3), root(6));
    EXPECT_EQ(root(6) * root(10), root(15, 2));
    // (√6 + √2)/4 squared = (2 + √3)/4.
    const Exact c15 = root(6, Rational(1, 4)) + root(2, Rational(1, 4));
    EXPECT_EQ(c15 * c15, Exact(Rational(1, 2)) + root(3, Rational(1, 4)));
}

TEST(Exact, DivisionRationalizes) {
    EXPECT_EQ(Exact(1) / root(7), root(7, Rational(1, 7)));
    EXPECT_EQ(Exact(1) / (root(2) + Exact(1)), root(2) - Exact(1));
    const Exact x = root(6) + root(3) - Exact(2) + root(5, 3);
    const Exact y = root(2) + Exact(Rational(1, 3)) + root(15);
    EXPECT_EQ((x / y) * y, x);
    EXPECT_THROW(Exact(1) / Exact(0), MathError);
}

// Radicands of any size: square-free by trial division below 10^18, kept whole above it
// unless they are perfect squares; never refused.
TEST(Exact, LargeRadicandsAreKeptNotRefused) {
    const Exact prime = root(9223372036854775783LL); // a prime near 2^63
    ASSERT_EQ(prime.terms().size(), 1U);
    EXPECT_EQ(prime.terms()[0].radicand, 9223372036854775783LL);
    const Exact product = root(3000000019LL) * root(3000000037LL);
    ASSERT_EQ(product.terms().size(), 1U);
    EXPECT_EQ(product.terms()[0].radicand.to_string(), "9000000168000000703");
    EXPECT_EQ(product * product, Exact(Rational(Integer(3000000019LL) * Integer(3000000037LL))));
    // A perfect square far beyond the bound is still found: (10^12 + 39)².
    const Integer p = Integer::power_of_ten(12) + Integer(39);
    EXPECT_EQ(Exact::sqrt_of(p * p), Exact(Rational(p)));
    EXPECT_EQ(Exact::sqrt_of(p * p * Integer(12)), Exact::sqrt_of(3, Rational(p * Integer(2))));
    // Two unfactored radicands that share a large factor: the sign and the division stay exact.
    const Integer q = Integer::power_of_ten(12) + Integer(61);
    const Exact x = Exact::sqrt_of(p * q) - Exact::sqrt_of(p) * Exact::sqrt_of(q);
    EXPECT_TRUE(x.is_zero());
    const Exact y = Exact::sqrt_of(p * q) + Exact::sqrt_of(q * Integer(2)) - Exact(Rational(q));
    EXPECT_EQ(y.sign(), (std::sqrt(p.to_long_double() * q.to_long_double()) + std::sqrt(2 * q.to_long_double()) -
                         q.to_long_double()) > 0 ? 1 : -1);
    EXPECT_EQ((Exact(1) / y) * y, Exact(1));
}

TEST(Exact, SignIsExact) {
    EXPECT_EQ((root(2) - Exact(1)).sign(), 1);
    EXPECT_EQ((root(2) - Exact(Rational(99, 70))).sign(), -1);     // 99/70 = 1.4142857 > √2
    EXPECT_EQ((root(2) - Exact(Rational(1393, 985))).sign(), 1);   // 1393/985 = 1.4142132 < √2
    EXPECT_EQ((root(6) + root(2) - root(15)).sign(), -1); // 3.8637 − 3.8730
    // Within 1e-16 of √2: too close for the decimal fast path, decided exactly.
    EXPECT_EQ((root(2) - Exact(Rational(54608393, 38613965))).sign(), 1);
    EXPECT_EQ((root(2) - Exact(Rational(131836323, 93222358))).sign(), -1);
    EXPECT_EQ((Exact(Rational(131836323, 93222358)) - root(2)).sign(), 1);
    EXPECT_EQ(Exact(0).sign(), 0);
    EXPECT_LT(root(2, Rational(1, 2)), root(3, Rational(1, 2)));
}

TEST(Exact, ToDoubleMatchesTheValue) {
    EXPECT_NEAR((root(6, Rational(1, 4)) + root(2, Rational(1, 4))).to_double(), std::cos(15.0 * M_PI / 180.0), 1e-15);
}

TEST(Number, ExactStaysExactApproximateSpreads) {
    const Number a = Number(root(2));
    const Number b = Number::approximate(0.5);
    EXPECT_TRUE((a * a).is_exact());
    EXPECT_EQ(a * a, Number(2));
    EXPECT_FALSE((a + b).is_exact());
    EXPECT_NEAR((a + b).to_double(), std::sqrt(2.0) + 0.5, 1e-15);
    EXPECT_TRUE((Number(0) * b).is_exact());
    EXPECT_TRUE((b * Number(0)).is_zero());
    EXPECT_TRUE((Number(0) / b).is_exact());
    EXPECT_FALSE((Number(0) + b).is_exact());
    EXPECT_TRUE(Number(Rational(9, 4)).sqrt().is_exact());
    EXPECT_EQ(Number(Rational(9, 4)).sqrt(), Number(Rational(3, 2)));
    EXPECT_FALSE(Number(root(2)).sqrt().is_exact());
    EXPECT_THROW(Number(-1).sqrt(), MathError);
    EXPECT_THROW(Number(1) / Number(0), MathError);
}

TEST(Trig, MultiplesOf15DegreesAreExact) {
    EXPECT_EQ(*exact_cos(Rational(0)), Exact(1));
    EXPECT_EQ(*exact_cos(Rational(15)), root(6, Rational(1, 4)) + root(2, Rational(1, 4)));
    EXPECT_EQ(*exact_cos(Rational(30)), root(3, Rational(1, 2)));
    EXPECT_EQ(*exact_cos(Rational(45)), root(2, Rational(1, 2)));
    EXPECT_EQ(*exact_cos(Rational(60)), Exact(Rational(1, 2)));
    EXPECT_EQ(*exact_cos(Rational(75)), root(6, Rational(1, 4)) - root(2, Rational(1, 4)));
    EXPECT_EQ(*exact_cos(Rational(90)), Exact(0));
    EXPECT_EQ(*exact_cos(Rational(135)), -root(2, Rational(1, 2)));
    EXPECT_EQ(*exact_cos(Rational(-60)), Exact(Rational(1, 2)));
    EXPECT_EQ(*exact_sin(Rational(30)), Exact(Rational(1, 2)));
    EXPECT_EQ(*exact_sin(Rational(270)), Exact(-1));
    for (int k = -30; k <= 30; ++k) {
        const double rad = 15.0 * k * M_PI / 180.0;
        EXPECT_NEAR(exact_cos(Rational(15 * k))->to_double(), std::cos(rad), 1e-14) << k;
        EXPECT_NEAR(exact_sin(Rational(15 * k))->to_double(), std::sin(rad), 1e-14) << k;
    }
    EXPECT_FALSE(exact_cos(Rational(45, 2)).has_value());
    EXPECT_FALSE(exact_cos(Rational(25)).has_value());
}

TEST(Trig, GeneralAnglesAreApproximate) {
    const Number c = cos_of(Angle::from_degrees(Number(25)));
    EXPECT_FALSE(c.is_exact());
    EXPECT_NEAR(c.to_double(), std::cos(25.0 * M_PI / 180.0), 1e-15);
}

TEST(Trig, SpecialArcCosinesAreRecognized) {
    EXPECT_EQ(acos_of(Number(Rational(1, 2))).degrees, Number(60));
    EXPECT_EQ(acos_of(Number(-root(2, Rational(1, 2)))).degrees, Number(135));
    EXPECT_EQ(acos_of(Number(root(6, Rational(1, 4)) - root(2, Rational(1, 4)))).degrees, Number(75));
    EXPECT_EQ(acos_of(Number(-1)).degrees, Number(180));
    EXPECT_EQ(acos_of(Number(0)).degrees, Number(90));
    const Angle general = acos_of(Number(root(6, Rational(1, 6))));
    EXPECT_FALSE(general.degrees.is_exact());
    EXPECT_NEAR(general.degrees.to_double(), 65.905157, 1e-5);
    EXPECT_THROW(acos_of(Number(Rational(3, 2))), MathError);
    EXPECT_THROW(acos_of(Number(root(2))), MathError);
}
