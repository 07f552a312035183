#pragma once

#include <cstdint>

#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/core/model/solution.hpp"

namespace qtutor {

// How heavy a worked exercise is to read and write by hand, measured on the
// exact numbers it shows: what a level's caps (content/sections.json, "caps")
// bound, so that a draw with monster numbers is redrawn instead of printed.
// A value too large for 64 bits counts as INT64_MAX.
struct ExerciseSize {
    int answer_surds = 0;                // distinct square roots in one component of the answer, at most
    std::int64_t answer_radicand = 1;    // the largest radicand in the answer
    std::int64_t answer_denominator = 1; // the largest denominator of a term of the answer
    std::int64_t mixed_radicand = 1;     // the same, in components with two or more kinds of root
    std::int64_t mixed_denominator = 1;
    std::int64_t step_radicand = 1;      // the same in the steps (a √n written as such counts n)
    std::int64_t step_denominator = 1;
    int step_lines = 0;                  // steps and substeps
};

ExerciseSize exercise_size(const Solution& solution);

// Whether the size is within every cap.
bool within_caps(const ExerciseSize& size, const LevelCaps& caps);

} // namespace qtutor
