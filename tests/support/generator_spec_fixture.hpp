#pragma once

#include <string>
#include <vector>

#include "qtutor/core/generate/generator_spec.hpp"

namespace qtutor::testing {

// The sections (slugs, chapter numbers, kinds, prompt forms) and difficulty
// ranges of content/sections.json, written out for the core tests, which cannot
// read the JSON catalog (test_core links qtutor_core only). test_content checks
// that this mirror and the real file agree. Titles and rules are left empty.
inline GeneratorSpec sections_json_spec() {
    using enum Kind;
    const auto standard = [](Kind kind, int prompts = 3) {
        return KindSpec{kind, std::vector<OperandForm>(static_cast<std::size_t>(prompts), OperandForm::Standard)};
    };
    const auto section = [](std::string slug, std::string chapter, std::vector<KindSpec> kinds) {
        SectionSpec s;
        s.slug = std::move(slug);
        s.chapter = std::move(chapter);
        s.kinds = std::move(kinds);
        return s;
    };
    GeneratorSpec spec;
    spec.sections = {
        section("parts", "1", {standard(Parts), standard(FromParts)}),
        section("norm", "2", {standard(Norm), standard(Length)}),
        section("normalize", "2", {standard(Normalize)}),
        section("conjugate", "3", {standard(Conjugate)}),
        section("inverse", "4", {standard(Inverse)}),
        section("dot", "5.a", {standard(Dot)}),
        section("sums", "5.b", {standard(Add), standard(Combine)}),
        section("product", "5.c", {standard(Product)}),
        section("rotation", "6", {standard(Rotation)}),
        section("angle", "7", {standard(Angle)}),
        section("exponential", "8", {standard(Exp)}),
        section("vector", "9.a", {standard(Vector)}),
        section("rotate", "9.b",
                {KindSpec{Rotate,
                          {OperandForm::Standard, OperandForm::Standard, OperandForm::Standard, OperandForm::AxisAngle,
                           OperandForm::AxisAngle, OperandForm::AxisAngle}}}),
        section("matrix", "10", {standard(Matrix), standard(Rodrigues)}),
    };

    DifficultyRange& easy = spec.difficulties[static_cast<std::size_t>(Difficulty::Easy)];
    easy.description = "small integers and clean results: perfect-square norms, special angles, axes of whole length";
    easy.components = {.max = 3, .min_nonzero = 2, .vector_min_nonzero = 2};
    easy.scalar_max = 3;
    easy.perfect_square_norm = {Length, Normalize, Inverse};
    easy.axes = {.list = {{0, 0, 1}, {1, 2, 2}, {0, 3, 4}, {2, 3, 6}}, .permute = true};
    easy.angles = {.degrees = {60, 90, 120, 180}};
    easy.rodrigues_angles = {.degrees = {60, 90, 120, 180}};
    easy.unit_quaternions = {.rotation_percent = 75, .normalized_max = 2, .normalized_perfect_square = true};
    easy.angle_inputs = {.unit_inputs = true, .special_result = true};

    DifficultyRange& medium = spec.difficulties[static_cast<std::size_t>(Difficulty::Medium)];
    medium.description = "larger integers, any small integer axis, multiples of 30° (Rodrigues: 15°); results exact";
    medium.components = {.max = 9, .min_nonzero = 3, .vector_min_nonzero = 2};
    medium.scalar_max = 5;
    medium.axes = {.max = 3};
    medium.angles = {.degrees = {30, 60, 90, 120, 150, 180, 210, 240, 270, 300, 330}};
    medium.rodrigues_angles = {.degrees = {15, 30, 45, 60, 75, 90, 105, 120, 135, 150, 165, 180}};
    medium.unit_quaternions = {.rotation_percent = 50, .normalized_max = 2, .normalized_perfect_square = false};
    medium.angle_inputs = {.unit_inputs = true, .special_result = false};

    DifficultyRange& hard = spec.difficulties[static_cast<std::size_t>(Difficulty::Hard)];
    hard.description = "fractions (halves, thirds) and roots in the inputs, general angles, quaternions that are not unit";
    hard.components = {.max = 6,
                       .min_nonzero = 3,
                       .vector_min_nonzero = 2,
                       .fraction_denominators = {2, 3},
                       .fraction_numerator_max = 9,
                       .fraction_percent = 35,
                       .root_radicands = {2, 3},
                       .root_coefficient_max = 2,
                       .root_percent = 15};
    hard.scalar_max = 5;
    hard.axes = {.max = 5};
    hard.angles = {.general_min = 5, .general_max = 355, .general_step = 5, .avoid_exact = true};
    hard.rodrigues_angles = {.general_min = 5, .general_max = 355, .general_step = 5, .avoid_exact = true};
    hard.unit_quaternions = {.rotation_percent = 0, .normalized_max = 4, .normalized_perfect_square = false};
    hard.angle_inputs = {.unit_inputs = false, .special_result = false};
    return spec;
}

} // namespace qtutor::testing
