#pragma once

#include <string>

#include "qtutor/core/model/problem.hpp"

namespace qtutor {

// One exercise of a sheet: the problem, where it belongs and how it is worded.
struct Exercise {
    // Stable across the students of a sheet: the section slug and the 1-based
    // index within the section ("norm-1", "product-2").
    std::string id;
    // The slug of the section it belongs to ("norm").
    std::string section;
    Problem problem;
    // Index of the prompt wording of problem.kind in content/sections.json (of the
    // story's wordings when `story` is set).
    int prompt = 0;
    // The word problem it is told as ("robot-joint"; KindSpec::story), or empty.
    std::string story{};
};

} // namespace qtutor
