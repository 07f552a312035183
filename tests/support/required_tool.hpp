#pragma once

#include <cstdlib>

#include <gtest/gtest.h>

// Skips the test when a tool it needs is missing on a developer's machine, but
// fails it in CI (CI set), where .ci/run installs every such tool: a CI run
// never passes by skipping what it was meant to check.
#define QTUTOR_REQUIRE_TOOL(available, name)                                   \
    do {                                                                       \
        if (!(available)) {                                                    \
            if (std::getenv("CI") != nullptr) FAIL() << (name) << " is missing in CI"; \
            GTEST_SKIP() << (name) << " is not installed";                     \
        }                                                                      \
    } while (false)
