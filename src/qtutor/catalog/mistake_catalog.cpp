#include "qtutor/catalog/mistake_catalog.hpp"

#include <map>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "qtutor/content/content.hpp"

namespace qtutor {

namespace {

struct Entry {
    std::string name;
    std::string feedback;
};

// Parsed once, on first use. Bad content is a bug: std::logic_error names the key.
const std::map<std::string, Entry, std::less<>>& catalog() {
    static const auto entries = [] {
        const auto json = nlohmann::json::parse(content::file("mistakes.json"));
        std::map<std::string, Entry, std::less<>> map;
        for (const auto& [key, value] : json.items()) {
            if (!value.is_object() || !value.contains("name") || !value.contains("feedback") ||
                !value["name"].is_string() || !value["feedback"].is_string()) {
                throw std::logic_error("content/mistakes.json: '" + key + "' needs the strings name and feedback");
            }
            map.emplace(key, Entry{value["name"].get<std::string>(), value["feedback"].get<std::string>()});
        }
        return map;
    }();
    return entries;
}

} // namespace

MistakeText mistake_text(std::string_view key) {
    const auto& entries = catalog();
    const auto it = entries.find(key);
    if (it == entries.end()) throw std::logic_error("content/mistakes.json has no entry " + std::string(key));
    return {it->second.name, it->second.feedback};
}

bool has_mistake_text(std::string_view key) { return catalog().contains(key); }

} // namespace qtutor
