#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace qtutor {

// The document templates a sheet is written with: mustache files named by
// their path under templates/ ("md/worksheet.mustache", "tex/preamble.mustache").
// A template includes another of its own folder by its stem: {{> preamble}}.
class TemplateSet {
public:
    // How a template's {{name}} is escaped for its format; {{{name}}} is not.
    using Escape = std::function<std::string(const std::string&)>;

    // The templates compiled into the program (templates/ of the source tree).
    static TemplateSet built_in();

    // The built-in templates, with every *.mustache file found under `directory`
    // (as md/NAME.mustache, tex/NAME.mustache or html/NAME.mustache) in place of the built-in one of
    // the same name, or added as a new partial. Throws qtutor::Error naming the
    // file for a missing directory, an unreadable file, a file outside md/,
    // tex/ and html/, or a template that does not parse (with kainjow's message).
    static TemplateSet from_directory(const std::filesystem::path& directory);

    // The text of the template `name`. Throws qtutor::Error for an unknown name.
    std::string_view text(std::string_view name) const;

    // The names of all templates of the set, sorted.
    std::vector<std::string> names() const;

    // Where template `name` came from: "built-in" or the file it was read from.
    std::string origin(std::string_view name) const;

    // Renders template `name` with `data`: objects are mustache contexts,
    // arrays lists, strings and numbers values, booleans flags; null and absent
    // keys are false. Partials come from the same folder of this set. Throws
    // qtutor::Error naming the template when kainjow reports a problem, a
    // partial names no template, or partials include each other without end.
    std::string render(std::string_view name, const nlohmann::json& data, const Escape& escape) const;

private:
    struct Entry {
        std::string text;
        std::string origin;
    };

    TemplateSet() = default;
    const Entry& entry(std::string_view name) const;
    // Throws qtutor::Error when template `name` includes itself through partials
    // (kainjow would recurse until the stack overflows).
    void check_no_cycle(const std::string& name, const std::string& folder, std::vector<std::string> path) const;

    std::map<std::string, Entry, std::less<>> m_templates;
    // The names whose partials were already checked for cycles (a roster renders
    // the same templates for every student), shared by copies; render may be
    // called from several threads at once.
    struct AcyclicNames {
        std::mutex mutex;
        std::set<std::string, std::less<>> names;
    };
    std::shared_ptr<AcyclicNames> m_acyclic = std::make_shared<AcyclicNames>();
};

} // namespace qtutor
