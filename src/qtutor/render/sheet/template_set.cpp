#include "qtutor/render/sheet/template_set.hpp"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <system_error>

#include <kainjow/mustache.hpp>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/templates/templates.hpp"

namespace qtutor {

namespace fs = std::filesystem;
namespace mustache = kainjow::mustache;

namespace {

constexpr std::string_view extension = ".mustache";

// kainjow ends its messages with " at <offset>"; a teacher wants a line number.
std::string located(const std::string& message, std::string_view text) {
    const std::size_t at = message.rfind(" at ");
    if (at == std::string::npos) return message;
    std::size_t offset = 0;
    const std::string digits = message.substr(at + 4);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return message;
    offset = std::stoul(digits);
    if (offset > text.size()) return message;
    std::size_t line = 1;
    for (std::size_t i = 0; i < offset; ++i) line += text[i] == '\n' ? 1 : 0;
    return message + " (line " + std::to_string(line) + ")";
}

void check_parses(const std::string& text, const std::string& origin) {
    const mustache::mustache parsed{text};
    if (!parsed.is_valid()) throw Error(origin + ": not a valid mustache template: " + located(parsed.error_message(), text));
}

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    if (in) text << in.rdbuf();
    if (!in || in.bad()) throw Error(path.string() + ": cannot read the template");
    return text.str();
}

// JSON as mustache data: null members are left out, so that {{#x}} is false for them.
mustache::data to_data(const nlohmann::json& value) {
    switch (value.type()) {
    case nlohmann::json::value_t::object: {
        mustache::data out{mustache::data::type::object};
        for (const auto& [key, member] : value.items()) {
            if (!member.is_null()) out[key] = to_data(member);
        }
        return out;
    }
    case nlohmann::json::value_t::array: {
        mustache::list items;
        items.reserve(value.size());
        for (const auto& member : value) items.push_back(to_data(member));
        return mustache::data{items};
    }
    case nlohmann::json::value_t::string: return mustache::data{value.get_ref<const std::string&>()};
    case nlohmann::json::value_t::boolean: return mustache::data{value.get<bool>()};
    case nlohmann::json::value_t::null: return mustache::data{false};
    default: return mustache::data{value.dump()}; // numbers
    }
}

// The template a partial tag names from `folder`: "preamble" is the template of
// the same folder, "tex/preamble.mustache" any template.
template <typename Map>
auto find_partial(const Map& templates, const std::string& name, const std::string& folder) {
    if (const auto it = templates.find(name); it != templates.end()) return it;
    return templates.find(folder + name + std::string(extension));
}

// The partial names a template's {{> name}} tags give, in order. A scan for
// the tags is enough to find cycles; kainjow itself reads the template.
std::vector<std::string> partial_tags(const std::string& text) {
    static const std::regex tag(R"(\{\{\s*>\s*([^}]*?)\s*\}\})");
    std::vector<std::string> names;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), tag); it != std::sregex_iterator(); ++it) {
        names.push_back((*it)[1].str());
    }
    return names;
}

// The data stack of kainjow's own context, with partials looked up in the set
// (not in the data, where a variable of the same name would shadow them).
class SetContext : public mustache::basic_context<std::string> {
public:
    SetContext(const mustache::data* data, const std::map<std::string, mustache::data, std::less<>>& partials,
               std::string folder)
        : m_data(data), m_partials(partials), m_folder(std::move(folder)) {}

    void push(const mustache::data* data) override { m_data.push(data); }
    void pop() override { m_data.pop(); }
    const mustache::data* get(const std::string& name) const override { return m_data.get(name); }

    const mustache::data* get_partial(const std::string& name) const override {
        if (const auto it = find_partial(m_partials, name, m_folder); it != m_partials.end()) return &it->second;
        if (m_missing.empty()) m_missing = name;
        return nullptr;
    }

    const std::string& missing() const { return m_missing; }

private:
    mustache::context<std::string> m_data;
    const std::map<std::string, mustache::data, std::less<>>& m_partials;
    std::string m_folder;
    mutable std::string m_missing;
};

} // namespace

TemplateSet TemplateSet::built_in() {
    TemplateSet set;
    for (const std::string_view name : templates::names()) {
        set.m_templates.emplace(std::string(name), Entry{std::string(templates::file(name)), "built-in"});
    }
    return set;
}

TemplateSet TemplateSet::from_directory(const fs::path& directory) {
    TemplateSet set = built_in();
    std::error_code error;
    if (!fs::is_directory(directory, error)) throw Error(directory.string() + ": no such templates directory");
    // Sorted, so that which file is reported first does not depend on the file system.
    std::vector<fs::path> files;
    fs::recursive_directory_iterator it(directory, error), end;
    if (error) throw Error(directory.string() + ": cannot read the templates directory: " + error.message());
    for (; it != end; it.increment(error)) {
        if (error) throw Error(directory.string() + ": cannot read the templates directory: " + error.message());
        if (it->path().extension() == extension && !it->is_directory(error)) files.push_back(it->path());
    }
    if (error) throw Error(directory.string() + ": cannot read the templates directory: " + error.message());
    std::sort(files.begin(), files.end());
    for (const fs::path& path : files) {
        const std::string name = path.lexically_relative(directory).generic_string();
        if (!name.starts_with("md/") && !name.starts_with("tex/") && !name.starts_with("html/")) {
            throw Error(path.string() + ": templates go in md/, tex/ or html/ (for example md/worksheet.mustache)");
        }
        std::string text = read_file(path);
        check_parses(text, path.string());
        set.m_templates.insert_or_assign(name, Entry{std::move(text), path.string()});
    }
    return set;
}

const TemplateSet::Entry& TemplateSet::entry(std::string_view name) const {
    const auto it = m_templates.find(name);
    if (it == m_templates.end()) throw Error("no template named " + std::string(name));
    return it->second;
}

std::string_view TemplateSet::text(std::string_view name) const { return entry(name).text; }

void TemplateSet::check_no_cycle(const std::string& name, const std::string& folder, std::vector<std::string> path) const {
    path.push_back(name);
    for (const auto& tag : partial_tags(entry(name).text)) {
        const auto it = find_partial(m_templates, tag, folder);
        if (it == m_templates.end()) continue; // reported by render, with what it looked for
        if (std::find(path.begin(), path.end(), it->first) != path.end()) {
            std::string chain;
            for (const auto& step : path) chain += step + " -> ";
            throw Error(entry(path.front()).origin + ": partials include each other without end: " + chain + it->first);
        }
        check_no_cycle(it->first, folder, path);
    }
}

std::string TemplateSet::origin(std::string_view name) const { return entry(name).origin; }

std::vector<std::string> TemplateSet::names() const {
    std::vector<std::string> out;
    for (const auto& [name, unused] : m_templates) out.push_back(name);
    return out;
}

std::string TemplateSet::render(std::string_view name, const nlohmann::json& data, const Escape& escape) const {
    const Entry& main = entry(name);
    std::map<std::string, mustache::data, std::less<>> partials;
    for (const auto& [partial_name, partial] : m_templates) {
        const std::string* text = &partial.text;
        partials.emplace(partial_name, mustache::data{mustache::partial{[text] { return *text; }}});
    }
    const std::string folder(name.substr(0, name.rfind('/') + 1));
    {
        const std::lock_guard lock(m_acyclic->mutex);
        if (!m_acyclic->names.contains(name)) {
            check_no_cycle(std::string(name), folder, {});
            m_acyclic->names.emplace(name);
        }
    }

    mustache::mustache tmpl{main.text};
    if (!tmpl.is_valid()) throw Error(main.origin + ": not a valid mustache template: " + located(tmpl.error_message(), main.text));
    tmpl.set_custom_escape(escape);
    const mustache::data root = to_data(data);
    SetContext context(&root, partials, folder);
    std::string out = tmpl.render(context);
    if (!tmpl.is_valid()) throw Error(main.origin + ": " + tmpl.error_message());
    if (!context.missing().empty()) {
        throw Error(main.origin + ": {{> " + context.missing() + "}} names no template (looked for " + folder +
                    context.missing() + std::string(extension) + ")");
    }
    return out;
}

} // namespace qtutor
