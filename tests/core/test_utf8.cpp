// The one UTF-8 walker: its validity rule at the edges Unicode draws, and the
// display width that error carets are placed with.
#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "qtutor/core/base/utf8.hpp"

namespace qtutor {
namespace {

// The characters of text as (code point, size, valid), in order.
struct Step {
    char32_t code;
    std::size_t size;
    bool valid;
    bool operator==(const Step&) const = default;
};

std::vector<Step> walk(std::string_view text) {
    std::vector<Step> steps;
    std::size_t expected_at = 0;
    for_each_codepoint(text, [&](const Utf8Char& c, std::size_t at) {
        EXPECT_EQ(at, expected_at);
        expected_at += c.size;
        steps.push_back({c.code, c.size, c.valid});
    });
    EXPECT_EQ(expected_at, text.size());
    return steps;
}

constexpr char32_t bad = U'\uFFFD';

TEST(Utf8, DecodesOneToFourByteCharacters) {
    EXPECT_EQ(walk("a\u00B0\u221A\U0001D400"),
              (std::vector<Step>{{U'a', 1, true}, {U'\u00B0', 2, true}, {U'\u221A', 3, true}, {U'\U0001D400', 4, true}}));
    EXPECT_EQ(walk("\x7F\xDF\xBF\xEF\xBF\xBF\xF4\x8F\xBF\xBF"),
              (std::vector<Step>{{0x7F, 1, true}, {0x7FF, 2, true}, {0xFFFF, 3, true}, {0x10FFFF, 4, true}}));
    EXPECT_TRUE(walk("").empty());
}

TEST(Utf8, WhatIsNotUtf8IsOneInvalidByteAtATime) {
    const Step invalid{bad, 1, false};
    // A stray continuation byte, a Latin-1 letter, bytes that never lead.
    EXPECT_EQ(walk("\x80"), (std::vector<Step>{invalid}));
    EXPECT_EQ(walk("Jos\xE9!"), (std::vector<Step>{{U'J', 1, true}, {U'o', 1, true}, {U's', 1, true}, invalid, {U'!', 1, true}}));
    EXPECT_EQ(walk("\xF5\x80\x80\x80").front(), invalid);
    EXPECT_EQ(walk("\xFF").front(), invalid);
    // Overlong forms: C0 and C1 never lead, E0 and F0 need a high enough second byte.
    EXPECT_EQ(walk("\xC0\xAF"), (std::vector<Step>{invalid, invalid}));
    EXPECT_EQ(walk("\xC1\xBF").front(), invalid);
    EXPECT_EQ(walk("\xE0\x9F\xBF").size(), 3U);
    EXPECT_EQ(walk("\xE0\xA0\x80"), (std::vector<Step>{{0x800, 3, true}}));
    EXPECT_EQ(walk("\xF0\x8F\xBF\xBF").size(), 4U);
    EXPECT_EQ(walk("\xF0\x90\x80\x80"), (std::vector<Step>{{0x10000, 4, true}}));
    // Surrogates and code points past U+10FFFF.
    EXPECT_EQ(walk("\xED\xA0\x80").size(), 3U);
    EXPECT_EQ(walk("\xED\x9F\xBF"), (std::vector<Step>{{0xD7FF, 3, true}}));
    EXPECT_EQ(walk("\xF4\x90\x80\x80").size(), 4U);
    // A sequence cut short, at the end or by another character: the next byte starts afresh.
    EXPECT_EQ(walk("\xE2\x88"), (std::vector<Step>{invalid, invalid}));
    EXPECT_EQ(walk("\xE2\x88x"), (std::vector<Step>{invalid, invalid, {U'x', 1, true}}));
    EXPECT_EQ(walk("\xC3\xC3\xA9"), (std::vector<Step>{invalid, {U'\u00E9', 2, true}}));
}

TEST(Utf8, ValidatesWholeTexts) {
    EXPECT_TRUE(is_valid_utf8(""));
    EXPECT_TRUE(is_valid_utf8("q\u0303 = [1, \u221A2, \u22121, 0] \U0001F600"));
    EXPECT_FALSE(is_valid_utf8("Jos\xE9"));
    EXPECT_FALSE(is_valid_utf8("\xED\xA0\x80"));
    EXPECT_FALSE(is_valid_utf8("ok\xE2\x88"));
}

TEST(Utf8, DisplayWidthCountsCharactersButNotCombiningMarks) {
    EXPECT_EQ(display_width(""), 0U);
    EXPECT_EQ(display_width("[1,2,3]"), 7U);
    EXPECT_EQ(display_width("\u221A2 \u2212 \u03C0"), 6U);
    // q̃, v̂, v⃗ and a combining half mark: one column each.
    EXPECT_EQ(display_width("q\u0303"), 1U);
    EXPECT_EQ(display_width("v\u0302"), 1U);
    EXPECT_EQ(display_width("v\u20D7\u2081"), 2U);
    EXPECT_EQ(display_width("a\uFE20"), 1U);
    // A byte that is not UTF-8 shows as one replacement character.
    EXPECT_EQ(display_width("Jos\xE9"), 4U);
    EXPECT_EQ(display_width("\xE2\x88x"), 3U);
}

TEST(Utf8, CaseFoldedIsLowerCaseInEveryScript) {
    EXPECT_EQ(case_folded("Ann"), U"ann");
    EXPECT_EQ(case_folded("\u00C9mile"), U"\u00E9mile");          // Émile
    EXPECT_EQ(case_folded("\u03A9\u039C\u0395\u0393\u0391"), U"\u03C9\u03BC\u03B5\u03B3\u03B1"); // ΩΜΕΓΑ
    EXPECT_EQ(case_folded("\u0416\u0430\u043D\u043D\u0430"), U"\u0436\u0430\u043D\u043D\u0430"); // Жанна
    EXPECT_EQ(case_folded("\u674E\u5A1C 7_x"), U"\u674E\u5A1C 7_x"); // no case: as it is
    EXPECT_NE(case_folded("\u00E9"), case_folded("e"));
}

} // namespace
} // namespace qtutor
