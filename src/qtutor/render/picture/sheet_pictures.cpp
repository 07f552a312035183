#include "qtutor/render/picture/sheet_pictures.hpp"

#include <stdexcept>

#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/render/text/file_name.hpp"
#include "qtutor/render/text/html_text.hpp"
#include "qtutor/render/text/markdown_text.hpp"
#include "qtutor/render/picture/rotation_picture.hpp"
#include "qtutor/render/picture/svg_picture.hpp"
#include "qtutor/render/picture/tikz_picture.hpp"

namespace qtutor {

namespace {

std::string picture_path(const std::string& id) { return "pictures/" + safe_file_name(id) + ".svg"; }

} // namespace

std::string picture_file(const Exercise& exercise) { return picture_path(exercise.id); }

void add_item_pictures(nlohmann::json& document, const SheetVariant& variant, DocumentFormat format) {
    bool any = false;
    std::size_t index = 0;
    for (auto& section : document.at("sections")) {
        for (auto& item : section.at("items")) {
            if (index >= variant.items.size()) throw std::logic_error("add_item_pictures: more items than the variant has");
            const SolvedExercise& solved = variant.items[index++];
            const auto picture = rotation_picture(solved.solution);
            if (!picture) continue;
            any = true;
            if (format == DocumentFormat::Latex) {
                item["picture"] = tikz_picture(*picture);
                item["picture_caption"] = picture->caption.latex;
            } else if (format == DocumentFormat::Markdown) {
                item["picture"] =
                    "![" + markdown_inline_text(picture->caption.text) + "](" + picture_file(solved.exercise) + ")";
                item["picture_caption"] = picture->caption.markdown;
            } else {
                item["picture"] = svg_picture(*picture, SvgPlacement::Inline, "picture-" + safe_file_name(solved.exercise.id));
                item["picture_caption"] = html_text(picture->caption.text);
            }
        }
    }
    if (index != variant.items.size()) throw std::logic_error("add_item_pictures: fewer items than the variant has");
    document["has_pictures"] = any;
}

std::vector<std::pair<std::string, std::string>> picture_files(const SheetVariant& variant) {
    std::vector<std::pair<std::string, std::string>> files;
    for (const auto& item : variant.items) {
        if (const auto picture = rotation_picture(item.solution)) {
            files.emplace_back(picture_file(item.exercise), svg_picture(*picture, SvgPlacement::File));
        }
    }
    return files;
}

std::vector<std::string> planned_picture_files(const std::vector<SectionPlan>& sections, const GeneratorSpec& spec) {
    std::vector<std::string> files;
    for (const SectionPlan& section : sections) {
        const SectionSelection selection = parse_section_selector(section.selector, spec);
        if (selection.kinds.empty()) continue;
        for (int index = 0; index < section.count; ++index) {
            const Kind kind = selection.kinds[static_cast<std::size_t>(index) % selection.kinds.size()];
            if (kind_info(kind).picture == Picture::Rotation) files.push_back(picture_path(selection.slug + "-" + std::to_string(index + 1)));
        }
    }
    return files;
}

} // namespace qtutor
