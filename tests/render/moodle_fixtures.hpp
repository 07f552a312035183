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

// The tolerance of every component: for an angle 0.1°; else half a unit of the 3rd
// significant figure of the answer's largest component (of the value for a scalar);
// 0 when every component is zero.
inline double expected_tolerance(const Solution& s) {
    if (s.answer.shape == AnswerShape::Angle) return 0.1;
    double x = 0;
    for (const auto& v : s.answer.values) x = std::max(x, std::fabs(v.to_double()));
    if (x == 0) return 0;
    int leading = static_cast<int>(std::floor(std::log10(x)));
    // log10 of a double near a power of ten may be off by one.
    if (std::pow(10.0, leading) > x * (1 + 1e-12)) --leading;
    if (std::pow(10.0, leading + 1) <= x * (1 - 1e-12)) ++leading;
    return 0.5 * std::pow(10.0, leading - 2);
}

} // namespace qtutor::testing
