#pragma once

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/core/model/exercise.hpp"
#include "qtutor/core/model/kind.hpp"

namespace qtutor {

// content/sections.json as data: the generator's spec (sections, kinds,
// difficulty ranges) and the prompt wordings of each kind, in the file's order.
struct SectionsContent {
    GeneratorSpec spec;
    std::vector<std::pair<Kind, std::vector<std::string>>> prompts;
    // The wordings of each word problem (KindSpec::story), by the story's name.
    std::vector<std::pair<std::string, std::vector<std::string>>> story_prompts{};
};

// Parses and validates the text of a sections.json: every key known, every
// kind known and in one section only, at least one prompt per kind, every
// prompt naming exactly the operands of its kind, sane ranges. Throws
// std::logic_error naming the place of the first problem (bad content is a bug).
SectionsContent parse_sections_content(std::string_view json_text);

// The spec of the embedded content/sections.json, parsed once on first use.
// Throws std::logic_error when the content is bad.
const GeneratorSpec& generator_spec();

// Prompt wording `index` of the kind, with placeholders in braces ("{q1}").
// Throws std::out_of_range when the kind has no wording with that index.
std::string_view prompt_template(Kind kind, int index);

// The exercise's prompt wording: its story's (Exercise::story) or else its kind's.
// Throws std::out_of_range like the overload above, or for an unknown story.
std::string_view prompt_template(const Exercise& exercise);

// The entry of the word problem named `story` ("robot-joint"), or nullptr.
const KindSpec* find_story(std::string_view story);

// The number of prompt wordings of the kind.
int prompt_count(Kind kind);

// The section with this slug (title, chapter number, rule). Throws
// qtutor::Error naming an unknown slug.
const SectionSpec& section(std::string_view slug);

// The section that teaches the kind. Throws std::logic_error when no section has it.
const SectionSpec& section_of(Kind kind);

// Every placeholder name a prompt may use: q q1 q2 a b real v axis angle.
std::span<const std::string_view> placeholder_names();

// The placeholder that stands for an operand of a usage string: Q1 → q1,
// VECTOR → v, ANGLE → angle. Throws std::logic_error for an unknown name.
std::string_view placeholder_of_operand(std::string_view usage_name);

// The placeholders a prompt of the kind must name, exactly, for the operand form
// (rotate: Standard {q} {v}, AxisAngle {axis} {angle} {v}); sorted by name.
// Empty when the kind has no such form.
std::vector<std::string_view> placeholders_for(Kind kind, OperandForm form);

// The placeholder names in a prompt, in order of appearance ("{q1} and {q2}"
// gives q1, q2). Throws std::logic_error for an unmatched or empty brace.
std::vector<std::string_view> prompt_placeholders(std::string_view prompt);

} // namespace qtutor
