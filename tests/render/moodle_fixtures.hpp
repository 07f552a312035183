#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "qtutor/core/model/solution.hpp"
#include "qtutor/render/sheet/moodle_xml.hpp"

// What the Moodle bank's tests share: the bank written in memory, and the
// tolerance rule worked out here rather than taken from the code under test.
namespace qtutor::testing {

inline std::string write_moodle_bank(const SheetHeader& header, const std::vector<SheetVariant>& variants) {
    std::ostringstream out;
    MoodleXmlWriter writer(out, header);
    for (const auto& v : variants) writer.add(v);
    writer.finish();
    return out.str();
}

// Half a unit of the 3rd significant figure; for an approximate answer at least
// the key's absolute tolerance; 0 for an exact zero.
inline double expected_tolerance(double value, const Solution& s) {
    bool approximate = false;
    for (const auto& v : s.answer.values) approximate = approximate || !v.is_exact();
    double rule = 0;
    const double x = std::fabs(value);
    if (x != 0) {
        int leading = static_cast<int>(std::floor(std::log10(x)));
        // log10 of a double near a power of ten may be off by one.
        if (std::pow(10.0, leading) > x * (1 + 1e-12)) --leading;
        if (std::pow(10.0, leading + 1) <= x * (1 - 1e-12)) ++leading;
        rule = 0.5 * std::pow(10.0, leading - 2);
    }
    if (approximate) rule = std::max(rule, s.answer.shape == AnswerShape::Angle ? 0.05 : 0.001);
    return rule;
}

} // namespace qtutor::testing
