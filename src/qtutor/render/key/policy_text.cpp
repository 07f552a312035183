#include "qtutor/render/key/policy_text.hpp"

#include <fmt/format.h>

namespace qtutor {

namespace {

// 1st, 2nd, 3rd, 4th, ... 11th, 12th, 13th, 21st.
std::string ordinal(int n) {
    const int tens = n % 100;
    const char* suffix = "th";
    if (tens < 11 || tens > 13) {
        if (n % 10 == 1) suffix = "st";
        else if (n % 10 == 2) suffix = "nd";
        else if (n % 10 == 3) suffix = "rd";
    }
    return fmt::format("{}{}", n, suffix);
}

} // namespace

std::string tolerance_rule(AnswerShape shape, const CheckPolicy& policy) {
    std::string rule;
    switch (shape) {
    case AnswerShape::Angle: rule = fmt::format("in degrees, within {}°", policy.angle_degrees); break;
    case AnswerShape::Scalar:
        rule = fmt::format("exact, or a decimal within half a unit of its {} significant figure",
                           ordinal(policy.significant_figures));
        break;
    case AnswerShape::Quaternion:
    case AnswerShape::Vector:
    case AnswerShape::Matrix:
    case AnswerShape::Parts:
        rule = fmt::format("exact, or decimals each within half a unit of the {} significant figure of the largest "
                           "component",
                           ordinal(policy.significant_figures));
        break;
    case AnswerShape::AxisAngle:
        rule = fmt::format("the unit axis exact, or decimals each within half a unit of the {} significant figure of "
                           "its largest component; the angle in degrees, within {}° (at 180° either axis sign)",
                           ordinal(policy.significant_figures), policy.angle_degrees);
        break;
    }
    if (policy.absolute_tolerance > 0) rule += fmt::format(", or within {}", policy.absolute_tolerance);
    return rule;
}

std::string answering_policy(const CheckPolicy& policy) {
    return fmt::format("How to answer: exact values (fractions, roots) or decimals to {0} significant figures; in a "
                       "quaternion, vector or matrix, {0} significant figures of its largest component, and every "
                       "component to as many decimal places. A whole number is read as exact. Angles in degrees, to "
                       "within {1} of a degree.",
                       policy.significant_figures, policy.angle_degrees);
}

} // namespace qtutor
