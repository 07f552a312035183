#include "qtutor/core/generate/generator_spec.hpp"

#include <stdexcept>

namespace qtutor {

std::string_view difficulty_name(Difficulty difficulty) {
    switch (difficulty) {
        case Difficulty::Easy: return "easy";
        case Difficulty::Medium: return "medium";
        case Difficulty::Hard: return "hard";
    }
    throw std::logic_error("difficulty_name: unknown difficulty");
}

std::optional<Difficulty> difficulty_from_name(std::string_view name) {
    for (const Difficulty difficulty : all_difficulties) {
        if (difficulty_name(difficulty) == name) return difficulty;
    }
    return std::nullopt;
}

const KindSpec* SectionSpec::find_kind(Kind kind) const {
    for (const auto& entry : kinds) {
        if (entry.kind == kind) return &entry;
    }
    return nullptr;
}

const SectionSpec* GeneratorSpec::find_section(std::string_view slug) const {
    for (const auto& section : sections) {
        if (section.slug == slug) return &section;
    }
    return nullptr;
}

const SectionSpec* GeneratorSpec::section_of(Kind kind) const {
    for (const auto& section : sections) {
        const KindSpec* found = section.find_kind(kind);
        if (found != nullptr && found->story.empty()) return &section;
    }
    return nullptr;
}

int GeneratorSpec::kind_points(Kind kind) const {
    const SectionSpec* section = section_of(kind);
    if (section == nullptr) throw std::logic_error("kind_points: no section has this kind");
    return section->find_kind(kind)->points;
}

} // namespace qtutor
