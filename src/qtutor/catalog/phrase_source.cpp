#include "qtutor/catalog/phrase_source.hpp"

#include <stdexcept>

#include "qtutor/core/model/kind.hpp"
#include "qtutor/catalog/phrase_catalog.hpp"

namespace qtutor {

std::optional<std::string> catalog_phrase(std::string_view key) {
    if (!has_phrase(key)) return std::nullopt;
    return std::string(phrase(key));
}

std::string step_phrase(const PhraseSource& phrases, std::string_view key) {
    if (key.empty()) return {};
    if (auto text = phrases(key)) return *text;
    throw std::logic_error("no phrase for the step key " + std::string(key));
}

std::string solution_title(const Solution& solution, const PhraseSource& phrases) {
    const KindInfo& info = kind_info(solution.problem.kind);
    if (auto text = phrases("kind." + std::string(info.name))) return *text;
    std::string summary(info.summary);
    if (!summary.empty() && summary[0] >= 'a' && summary[0] <= 'z') summary[0] = static_cast<char>(summary[0] - 'a' + 'A');
    return summary;
}

} // namespace qtutor
