#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "qtutor/core/model/expr.hpp"
#include "qtutor/core/math/number.hpp"
#include "qtutor/render/print/expr_printer.hpp"

namespace qtutor::detail {

// One term c·√s of a laid-out numerator: c ≥ 0 and s = 1 for the rational part.
struct LaidOutTerm {
    bool minus = false; // joined with " − " instead of " + " (never the first term)
    Integer coefficient = 0;
    Integer radicand = 1;
};

// How a number is written, whatever the syntax: a leading minus, then either
// decimal digits or a numerator of terms over denominator·√denominator_radicand.
// The printers only choose the tokens (√2 / sqrt(2) / \sqrt{2}).
struct NumberLayout {
    bool negative = false;
    std::string decimal;                   // non-empty: written as these digits ("65.91", "22.5")
    std::vector<LaidOutTerm> numerator;    // in the chapter's order: rational part, then descending roots
    Integer denominator = 1;
    Integer denominator_radicand = 1; // > 1: the root stays below, 1/√7 and 2/(3√6)
};

// The digits of r ≥ 0 to `places` decimals, rounded half up: 1/8 to 2 places is "0.13",
// 0.50 read from a student stays "0.50". Exact for any size of r.
std::string fixed_decimal(const Rational& r, int places);

// The places r needs as a decimal when its denominator has no prime but 2 and 5
// (45/2 → 1, 3/8 → 3); otherwise nothing.
std::optional<int> terminating_decimal_places(const Rational& r);

// The textbook layout of n: reduced fractions with the sign in front, roots by
// descending radicand after the rational part, a positive term first where one
// exists. Approximate values get options.decimals places (degree_decimals when
// in_degrees, where exact terminating fractions print as decimals too: 22.5).
NumberLayout layout_number(const Number& n, NumberForm form, const PrintOptions& options, bool in_degrees);

// n's value when it is an exact integer that fits 64 bits (the
// printers' fast path: most numbers in the steps are small integers, and they
// print the same in every form); otherwise nothing.
std::optional<std::int64_t> exact_integer(const Number& n);

} // namespace qtutor::detail
