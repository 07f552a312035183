#include "qtutor/catalog/phrase_catalog.hpp"

#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "qtutor/content/content.hpp"

namespace qtutor {

namespace {

// Parsed once, on first use: a flat map from key to phrase.
const std::map<std::string, std::string, std::less<>>& catalog() {
    static const auto phrases = [] {
        const auto json = nlohmann::json::parse(content::file("phrases.json"));
        std::map<std::string, std::string, std::less<>> map;
        for (const auto& [key, value] : json.items()) map.emplace(key, value.get<std::string>());
        return map;
    }();
    return phrases;
}

} // namespace

std::string_view phrase(std::string_view key) {
    const auto& phrases = catalog();
    const auto it = phrases.find(key);
    if (it == phrases.end()) throw std::logic_error("content/phrases.json has no phrase " + std::string(key));
    return it->second;
}

bool has_phrase(std::string_view key) { return catalog().contains(key); }

} // namespace qtutor
