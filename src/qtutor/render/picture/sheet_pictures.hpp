#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"

// The rotation pictures of an answer key: TikZ in LaTeX, a linked SVG file in
// Markdown (many Markdown viewers, GitHub's among them, drop inline <svg>),
// inline SVG in HTML.
namespace qtutor {

// Where a Markdown answer key finds the picture of an exercise, relative to
// its own folder: "pictures/rotate-1.svg".
std::string picture_file(const Exercise& exercise);

// Adds the picture of each rotation item to the data of an answer key made by
// sections_data (its "sections" list, items in the variant's order): the item
// values `picture` (LaTeX: a tikzpicture; Markdown: ![caption](pictures/ID.svg);
// other formats: an inline <svg> element) and `picture_caption` (LaTeX and
// Markdown with $…$ math; other formats HTML text), and the document value
// `has_pictures`. Throws std::logic_error when the data and the variant differ.
void add_item_pictures(nlohmann::json& document, const SheetVariant& variant, DocumentFormat format);

// The SVG files the Markdown answer key of the variant links to: the path of
// each (picture_file) and its text.
std::vector<std::pair<std::string, std::string>> picture_files(const SheetVariant& variant);

// The paths picture_files will give for any variant of a sheet of these
// sections (their selectors and counts), known before anything is drawn:
// generate_exercises cycles through each section's kinds and names the items
// slug-1, slug-2, ... Throws like parse_section_selector.
std::vector<std::string> planned_picture_files(const std::vector<SectionPlan>& sections, const GeneratorSpec& spec);

} // namespace qtutor
