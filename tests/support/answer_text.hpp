#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/math/number.hpp"
#include "qtutor/core/model/solution.hpp"

// Answers written as text a student could type, for the checker's tests: exact
// values as sums of r*sqrt(s) terms ("3/4*sqrt(2) - 1/2"), approximate ones (or
// any value, on request) as decimals with a given number of significant figures.
namespace qtutor::testing {

inline std::string rational_text(const Rational& r) {
    std::string text = r.num().to_string();
    if (r.den() != 1) text += "/" + r.den().to_string();
    return text;
}

// 1/2*sqrt(6) + 3/4*sqrt(2) - 1: every term r·√s with its sign between terms.
inline std::string exact_text(const Exact& x) {
    if (x.is_zero()) return "0";
    std::string text;
    bool first = true;
    for (const auto& t : x.terms()) {
        const Rational c = t.coefficient.abs();
        std::string body;
        if (t.radicand == 1) {
            body = rational_text(c);
        } else {
            const std::string root = "sqrt(" + t.radicand.to_string() + ")";
            body = c == Rational(1) ? root : rational_text(c) + "*" + root;
        }
        if (first) {
            text = (t.coefficient.sign() < 0 ? "-" : "") + body;
        } else {
            text += (t.coefficient.sign() < 0 ? " - " : " + ") + body;
        }
        first = false;
    }
    return text;
}

// x rounded to `figures` significant figures, in fixed notation (the reader reads no exponents).
inline std::string decimal_text(double x, int figures) {
    if (std::fabs(x) < 1e-9) return "0";
    const int magnitude = static_cast<int>(std::floor(std::log10(std::fabs(x))));
    const int places = std::max(0, figures - 1 - magnitude);
    std::vector<char> buffer(64 + static_cast<std::size_t>(std::max(0, magnitude)));
    std::snprintf(buffer.data(), buffer.size(), "%.*f", places, x);
    return buffer.data();
}

// Exact values exactly, approximate ones to 12 significant figures; or every value
// as a decimal when `figures` > 0.
inline std::string number_text(const Number& n, int figures = 0) {
    if (figures > 0) return decimal_text(n.to_double(), figures);
    if (n.is_exact()) return exact_text(n.exact());
    return decimal_text(n.to_double(), 12);
}

// How a quaternion is written.
enum class QuaternionStyle { Brackets, Units };

inline std::string joined(const std::vector<Number>& values, std::size_t from, std::size_t to, int figures) {
    std::string text;
    for (std::size_t i = from; i < to; ++i) {
        if (i > from) text += ", ";
        text += number_text(values[i], figures);
    }
    return text;
}

// The answer of a shape as text: [w, x, y, z] or (w) + (x)i + (y)j + (z)k, (x, y, z),
// [[a, b, c], [d, e, f], [g, h, i]], "a, (x, y, z)", a number, an angle with °,
// "(x, y, z), θ°" (axis-angle).
inline std::string answer_text(AnswerShape shape, const std::vector<Number>& values, int figures = 0,
                               QuaternionStyle style = QuaternionStyle::Brackets) {
    switch (shape) {
    case AnswerShape::Scalar: return number_text(values.at(0), figures);
    case AnswerShape::Angle: return number_text(values.at(0), figures) + "\u00B0";
    case AnswerShape::Quaternion:
        if (style == QuaternionStyle::Units) {
            return "(" + number_text(values.at(0), figures) + ") + (" + number_text(values.at(1), figures) + ")i + (" +
                   number_text(values.at(2), figures) + ")j + (" + number_text(values.at(3), figures) + ")k";
        }
        return "[" + joined(values, 0, 4, figures) + "]";
    case AnswerShape::Vector: return "(" + joined(values, 0, 3, figures) + ")";
    case AnswerShape::Matrix:
        return "[[" + joined(values, 0, 3, figures) + "], [" + joined(values, 3, 6, figures) + "], [" +
               joined(values, 6, 9, figures) + "]]";
    case AnswerShape::Parts: return number_text(values.at(0), figures) + ", (" + joined(values, 1, 4, figures) + ")";
    case AnswerShape::AxisAngle: return "(" + joined(values, 0, 3, figures) + "), " + number_text(values.at(3), figures) + "\u00B0";
    }
    return {};
}

} // namespace qtutor::testing
