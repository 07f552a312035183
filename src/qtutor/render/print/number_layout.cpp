#include "qtutor/render/print/number_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/math/rational.hpp"

namespace qtutor::detail {

namespace {

Integer lcm(const Integer& a, const Integer& b) { return a / gcd(a, b) * b; }

// Digits of an approximate value; a value that rounds to zero loses its sign.
NumberLayout decimal_layout(double value, int places) {
    NumberLayout layout;
    layout.decimal = fmt::format("{:.{}f}", std::fabs(value), std::max(places, 0));
    const bool nonzero = std::any_of(layout.decimal.begin(), layout.decimal.end(), [](char c) { return c >= '1' && c <= '9'; });
    layout.negative = value < 0 && nonzero;
    return layout;
}

// 45/2 → "22.5": the digits of a terminating rational, else nothing.
std::optional<std::string> terminating_decimal(const Rational& r) {
    const std::optional<int> places = terminating_decimal_places(r);
    if (!places) return std::nullopt;
    return fixed_decimal(r.abs(), *places);
}

} // namespace

std::optional<int> terminating_decimal_places(const Rational& r) {
    Integer den = r.den();
    int twos = 0;
    int fives = 0;
    while ((den % 2).is_zero()) { den /= 2; ++twos; }
    while ((den % 5).is_zero()) { den /= 5; ++fives; }
    if (!den.is_one()) return std::nullopt;
    return std::max(twos, fives);
}

std::string fixed_decimal(const Rational& r, int places) {
    places = std::max(places, 0);
    const Integer scale = Integer::power_of_ten(places);
    // round(r·10^places) = ⌊(2·num·10^places + den) / (2·den)⌋ for r ≥ 0.
    const Integer scaled = (Integer(2) * r.num() * scale + r.den()) / (Integer(2) * r.den());
    std::string digits = scaled.to_string();
    const auto width = static_cast<std::size_t>(places) + 1;
    if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
    if (places > 0) digits.insert(digits.size() - static_cast<std::size_t>(places), ".");
    return digits;
}

std::optional<std::int64_t> exact_integer(const Number& n) {
    if (!n.is_exact()) return std::nullopt;
    const auto& terms = n.exact().terms();
    if (terms.empty()) return 0;
    if (terms.size() != 1 || !terms[0].radicand.is_one() || !terms[0].coefficient.is_integer()) return std::nullopt;
    return terms[0].coefficient.num().to_int64();
}

NumberLayout layout_number(const Number& n, NumberForm form, const PrintOptions& options, bool in_degrees) {
    if (!n.is_exact()) return decimal_layout(n.to_double(), in_degrees ? options.degree_decimals : options.decimals);

    const auto& terms = n.exact().terms();
    NumberLayout layout;
    if (terms.empty()) {
        layout.numerator.push_back({false, 0, 1});
        return layout;
    }

    if ((in_degrees || options.decimal_numbers) && n.exact().is_rational() && !terms[0].coefficient.is_integer()) {
        if (auto digits = terminating_decimal(terms[0].coefficient)) {
            layout.negative = terms[0].coefficient.sign() < 0;
            layout.decimal = *digits;
            return layout;
        }
    }

    if (terms.size() == 1 && terms[0].radicand > 1 && form == NumberForm::RootInDenominator && !options.rationalize) {
        // (p/q)√s = (p·s/q)/√s: the chapter's form after dividing by a root.
        const Rational above = terms[0].coefficient * Rational(terms[0].radicand);
        layout.negative = above.sign() < 0;
        layout.numerator.push_back({false, above.num().abs(), 1});
        layout.denominator = above.den();
        layout.denominator_radicand = terms[0].radicand;
        return layout;
    }

    // Canonical order is by ascending radicand; the chapter writes the rational
    // part first, then the roots by descending radicand: (2 + √3)/4, (√6 + √2)/4.
    std::vector<SurdTerm> ordered(terms.begin(), terms.end());
    const auto roots_begin = ordered.begin() + (ordered.front().radicand.is_one() ? 1 : 0);
    std::reverse(roots_begin, ordered.end());

    Integer denominator = 1;
    for (const auto& term : ordered) denominator = lcm(denominator, term.coefficient.den());
    std::vector<Integer> numerators;
    for (const auto& term : ordered) numerators.push_back(term.coefficient.num() * (denominator / term.coefficient.den()));

    const bool all_negative = std::all_of(numerators.begin(), numerators.end(), [](const Integer& v) { return v.sign() < 0; });
    if (all_negative) {
        layout.negative = true;
        for (auto& v : numerators) v = -v;
    } else if (numerators.front().sign() < 0) {
        // Lead with a positive term: (√2 − √6)/4 rather than (−√6 + √2)/4.
        const auto positive = std::find_if(numerators.begin(), numerators.end(), [](const Integer& v) { return v.sign() > 0; });
        const auto index = positive - numerators.begin();
        std::rotate(numerators.begin(), positive, positive + 1);
        std::rotate(ordered.begin(), ordered.begin() + index, ordered.begin() + index + 1);
    }

    // Without a denominator to hold them together, −2 − √3 keeps a minus on every term.
    const bool minus_each = all_negative && denominator.is_one();
    for (std::size_t i = 0; i < ordered.size(); ++i) {
        layout.numerator.push_back({numerators[i].sign() < 0 || (minus_each && i > 0), numerators[i].abs(), ordered[i].radicand});
    }
    layout.denominator = denominator;
    return layout;
}

} // namespace qtutor::detail
