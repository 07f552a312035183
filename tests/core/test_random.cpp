// Known-answer tests of the generator every sheet depends on. The expected
// numbers were computed independently, with a few lines of Python implementing
// the published SplitMix64, FNV-1a and the rejection rule of random.hpp.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "qtutor/core/base/random.hpp"

namespace qtutor {
namespace {

TEST(SplitMix64, SeedZeroGivesThePublishedSequence) {
    SplitMix64 rng(0);
    const std::array<std::uint64_t, 5> expected{0xE220A8397B1DCDAFULL, 0x6E789E6AA1B965F4ULL, 0x06C45D188009454FULL,
                                                0xF88BB8A8724C81ECULL, 0x1B39896A51A8749BULL};
    for (const std::uint64_t value : expected) EXPECT_EQ(rng.next(), value);
}

TEST(SplitMix64, Seed1234567GivesThePublishedSequence) {
    SplitMix64 rng(1234567);
    // 6457827717110365317 is the first output in Vigna's reference test.
    const std::array<std::uint64_t, 5> expected{6457827717110365317ULL, 0x2C73F08458540FA5ULL, 0x883EBCE5A3F27C77ULL,
                                                0x3FBEF740E9177B3FULL, 0xE3B8346708CB5ECDULL};
    for (const std::uint64_t value : expected) EXPECT_EQ(rng.next(), value);
}

TEST(SplitMix64, UniformKnownAnswers) {
    SplitMix64 dice(42);
    const std::array<std::int64_t, 12> rolls{2, 2, 1, 1, 5, 1, 2, 3, 2, 3, 6, 5};
    for (const std::int64_t roll : rolls) EXPECT_EQ(dice.uniform(1, 6), roll);

    SplitMix64 signed_range(7);
    const std::array<std::int64_t, 10> values{-1, 0, -3, 0, 2, 3, 2, -3, 3, -3};
    for (const std::int64_t value : values) EXPECT_EQ(signed_range.uniform(-3, 3), value);
}

TEST(SplitMix64, UniformRejectsTheIncompleteBlock) {
    // For 2^63 + 1 values the incomplete block is 2^63 − 1 words wide: about half
    // of the draws are rejected (7 of the 15 words here). `next() % span` alone
    // would give 7960286522194355700 as the second value.
    SplitMix64 rng(0);
    const std::int64_t high = std::numeric_limits<std::int64_t>::max();
    const std::array<std::uint64_t, 8> expected{7070836379803831726, 8686239339925766635, 5009149828745571131,
                                                8338494477124284581, 4815235170193628917, 441810434672810874,
                                                1017661051295672622, 3841024119370698008};
    // [−1, 2^63 − 1] holds 2^63 + 1 values; the offset from −1 is what Python computed.
    for (const std::uint64_t offset : expected) {
        EXPECT_EQ(static_cast<std::uint64_t>(rng.uniform(-1, high)) + 1, offset);
    }
}

TEST(SplitMix64, UniformBoundsAndEdgeCases) {
    SplitMix64 rng(99);
    EXPECT_EQ(rng.uniform(5, 5), 5);
    EXPECT_THROW(rng.uniform(3, 2), std::invalid_argument);
    bool saw_low = false;
    bool saw_high = false;
    for (int i = 0; i < 1000; ++i) {
        const std::int64_t v = rng.uniform(-2, 2);
        ASSERT_GE(v, -2);
        ASSERT_LE(v, 2);
        saw_low = saw_low || v == -2;
        saw_high = saw_high || v == 2;
    }
    EXPECT_TRUE(saw_low);
    EXPECT_TRUE(saw_high);
    // The whole 64-bit range: every word is a value, the raw bits reinterpreted.
    SplitMix64 full(0);
    const auto min = std::numeric_limits<std::int64_t>::min();
    const auto max = std::numeric_limits<std::int64_t>::max();
    EXPECT_EQ(static_cast<std::uint64_t>(full.uniform(min, max)) - static_cast<std::uint64_t>(min), 0xE220A8397B1DCDAFULL);
}

TEST(SplitMix64, ChanceAtTheEndsDrawsNothing) {
    SplitMix64 rng(5);
    const std::uint64_t before = rng.state();
    EXPECT_FALSE(rng.chance(0));
    EXPECT_TRUE(rng.chance(100));
    EXPECT_EQ(rng.state(), before);
    int hits = 0;
    for (int i = 0; i < 10000; ++i) hits += rng.chance(30) ? 1 : 0;
    EXPECT_GT(hits, 2700);
    EXPECT_LT(hits, 3300);
}

TEST(Fnv1a64, PublishedVectors) {
    EXPECT_EQ(fnv1a_64(""), 0xCBF29CE484222325ULL);
    EXPECT_EQ(fnv1a_64("a"), 0xAF63DC4C8601EC8CULL);
    EXPECT_EQ(fnv1a_64("foobar"), 0x85944171F73967E8ULL);
}

TEST(DeriveSeed, KnownAnswersAndSensitivity) {
    EXPECT_EQ(derive_seed(42, "alice"), 0x17EE723FD44F7B5EULL);
    EXPECT_EQ(derive_seed(42, "bob"), 0x712E08EF5F00C8E4ULL);
    EXPECT_EQ(derive_seed(0, ""), 0x8932C885A3FE960EULL);
    EXPECT_EQ(derive_seed(2026, "s-001"), 0x9D6D7CAFA3DA88D0ULL);
    EXPECT_NE(derive_seed(43, "alice"), derive_seed(42, "alice"));
    EXPECT_NE(derive_seed(42, "alice "), derive_seed(42, "alice"));
}

} // namespace
} // namespace qtutor
