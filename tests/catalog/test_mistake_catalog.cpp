// content/mistakes.json as the program embeds it: a name and feedback for every
// mistake and note key the checker can give.
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/check/mistakes.hpp"
#include "qtutor/catalog/mistake_catalog.hpp"

using namespace qtutor;

TEST(MistakeCatalog, EveryMistakeAndNoteKeyIsExplained) {
    for (const auto keys : {all_mistake_keys(), all_note_keys()}) {
        for (const auto key : keys) {
            ASSERT_TRUE(has_mistake_text(key)) << key;
            const MistakeText t = mistake_text(key);
            EXPECT_FALSE(t.name.empty()) << key;
            EXPECT_GE(t.feedback.size(), 40U) << key << ": feedback says what went wrong and the rule";
            EXPECT_EQ(t.feedback.back(), '.') << key;
        }
    }
    EXPECT_EQ(mistake_text("product.order").name, "Product in the wrong order");
}

TEST(MistakeCatalog, AnUnknownKeyIsABug) {
    EXPECT_FALSE(has_mistake_text("product.frobnicated"));
    EXPECT_THROW((void)mistake_text("product.frobnicated"), std::logic_error);
}
