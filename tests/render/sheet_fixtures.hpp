#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/core/generate/solved_exercises.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"

// Sheets as `qtutor sheet` makes them: generated from a seed, every exercise
// solved by the solver `qtutor solve` uses.
namespace qtutor::testing {

// The name the issue asks every document to survive.
inline const std::string hostile_name = "O'Brien & Co. \\input{x} $50 #1 50% ~_^{}";

inline SheetVariant make_variant(Difficulty difficulty, std::uint64_t seed, int count_per_section,
                                 std::optional<Student> student = std::nullopt,
                                 const std::vector<std::string>& sections = {"all"}) {
    const GeneratorSpec& spec = generator_spec();
    return SheetVariant{std::move(student), seed,
                        solved_exercises(resolve_sections(sections, spec), count_per_section, difficulty, spec, seed)};
}

// How many times `what` stands in `text`, not overlapping.
inline std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t count = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++count;
    return count;
}

inline SheetHeader sample_header() { return SheetHeader{"Quaternions: homework 3", "Springfield High", "Math 101", "2024-05-01"}; }

} // namespace qtutor::testing
