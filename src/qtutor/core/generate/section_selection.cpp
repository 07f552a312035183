// resolve_sections and parse_section_selector: what --sections accepts.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"

namespace qtutor {

std::string_view trim_entry(std::string_view text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    const auto last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

namespace {

// "5" names 5.a, 5.b and 5.c; "5.c" names only itself.
bool chapter_matches(std::string_view chapter, std::string_view name) {
    if (chapter == name) return true;
    return chapter.size() > name.size() && chapter.starts_with(name) && chapter[name.size()] == '.';
}

std::string valid_names(const GeneratorSpec& spec) {
    std::string slugs;
    std::vector<std::string> seen_chapters;
    std::string chapters;
    std::string kinds;
    for (const SectionSpec& section : spec.sections) {
        slugs += (slugs.empty() ? "" : ", ") + section.slug;
        if (std::find(seen_chapters.begin(), seen_chapters.end(), section.chapter) == seen_chapters.end()) {
            seen_chapters.push_back(section.chapter);
            chapters += (chapters.empty() ? "" : ", ") + section.chapter;
        }
        for (const KindSpec& kind : section.kinds) {
            if (!kind.story.empty()) continue; // a story's kind is named by the section that teaches it
            const std::string name(kind_info(kind.kind).name);
            if (spec.find_section(name) == nullptr) kinds += (kinds.empty() ? "" : ", ") + name;
        }
    }
    return "all; sections " + slugs + "; chapter numbers " + chapters + "; kinds " + kinds;
}

// One entry of the result while it is being built.
struct Selected {
    const SectionSpec* section;
    std::vector<Kind> kinds; // empty while the whole section is selected
    bool whole = false;
};

void select(std::vector<Selected>& selected, const SectionSpec& section, std::optional<Kind> kind) {
    auto it = std::find_if(selected.begin(), selected.end(), [&](const Selected& s) { return s.section == &section; });
    if (it == selected.end()) {
        selected.push_back({&section, {}, false});
        it = selected.end() - 1;
    }
    if (!kind) {
        it->whole = true;
    } else if (std::find(it->kinds.begin(), it->kinds.end(), *kind) == it->kinds.end()) {
        it->kinds.push_back(*kind);
    }
}

std::string selector_text(const Selected& s) {
    std::string text = s.section->slug;
    if (s.whole || s.kinds.size() == s.section->kinds.size()) return text;
    char separator = ':';
    // In the section's order, whatever order the user named them in.
    for (const KindSpec& k : s.section->kinds) {
        if (std::find(s.kinds.begin(), s.kinds.end(), k.kind) == s.kinds.end()) continue;
        text += separator;
        text += kind_info(k.kind).name;
        separator = '+';
    }
    return text;
}

} // namespace

SectionSelection parse_section_selector(std::string_view selector, const GeneratorSpec& spec) {
    const auto colon = selector.find(':');
    const std::string slug(selector.substr(0, colon));
    const SectionSpec* section = spec.find_section(slug);
    if (section == nullptr) throw Error("unknown section '" + slug + "'; valid: " + valid_names(spec));
    SectionSelection selection{section->slug, {}};
    if (colon == std::string_view::npos) {
        for (const KindSpec& k : section->kinds) selection.kinds.push_back(k.kind);
        return selection;
    }
    std::string_view rest = selector.substr(colon + 1);
    while (true) {
        const auto plus = rest.find('+');
        const std::string name(rest.substr(0, plus));
        const auto kind = kind_from_name(name);
        if (!kind || section->find_kind(*kind) == nullptr) {
            std::string kinds;
            for (const KindSpec& k : section->kinds) kinds += (kinds.empty() ? "" : ", ") + std::string(kind_info(k.kind).name);
            throw Error("section '" + slug + "' has no kind '" + name + "'; it has " + kinds);
        }
        if (std::find(selection.kinds.begin(), selection.kinds.end(), *kind) == selection.kinds.end()) {
            selection.kinds.push_back(*kind);
        }
        if (plus == std::string_view::npos) break;
        rest = rest.substr(plus + 1);
    }
    return selection;
}

std::vector<std::string> resolve_sections(const std::vector<std::string>& names, const GeneratorSpec& spec) {
    if (names.empty()) throw Error("no section given; valid: " + valid_names(spec));
    std::vector<Selected> selected;
    for (const std::string& raw : names) {
        const std::string_view name = trim_entry(raw);
        if (name == "all") {
            for (const SectionSpec& section : spec.sections) {
                if (!section.optional) select(selected, section, std::nullopt);
            }
            continue;
        }
        if (name.find(':') != std::string_view::npos) {
            const SectionSelection selection = parse_section_selector(name, spec);
            const SectionSpec& section = *spec.find_section(selection.slug);
            // A selector naming every kind is the whole section.
            if (selection.kinds.size() == section.kinds.size()) {
                select(selected, section, std::nullopt);
            } else {
                for (const Kind kind : selection.kinds) select(selected, section, kind);
            }
            continue;
        }
        if (const SectionSpec* section = spec.find_section(name)) {
            select(selected, *section, std::nullopt);
            continue;
        }
        bool matched = false;
        for (const SectionSpec& section : spec.sections) {
            if (section.optional || !chapter_matches(section.chapter, name)) continue;
            select(selected, section, std::nullopt);
            matched = true;
        }
        if (matched) continue;
        if (const auto kind = kind_from_name(name)) {
            if (const SectionSpec* section = spec.section_of(*kind)) {
                select(selected, *section, *kind);
                continue;
            }
        }
        throw Error("unknown section '" + std::string(name) + "'; valid: " + valid_names(spec));
    }
    std::vector<std::string> result;
    result.reserve(selected.size());
    for (const Selected& s : selected) result.push_back(selector_text(s));
    return result;
}

} // namespace qtutor
