#include "qtutor/render/text/csv_text.hpp"

#include <algorithm>

namespace qtutor {

namespace {

bool starts_formula(std::string_view text) {
    return !text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string_view::npos;
}

// [+-] digits [. digits], or [+-] . digits.
bool is_plain_number(std::string_view text) {
    if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
    const std::size_t dot = text.find('.');
    const std::string_view whole = text.substr(0, dot);
    const std::string_view decimals = dot == std::string_view::npos ? std::string_view() : text.substr(dot + 1);
    const auto digits = [](std::string_view s) {
        return s.find_first_not_of("0123456789") == std::string_view::npos;
    };
    return digits(whole) && digits(decimals) && (!whole.empty() || !decimals.empty());
}

// A formula, or one behind any number of ': csv_field puts one ' more in front.
bool needs_guard(std::string_view text) {
    const std::size_t start = std::min(text.find_first_not_of('\''), text.size());
    const std::string_view rest = text.substr(start);
    return starts_formula(rest) && !is_plain_number(rest);
}

} // namespace

std::string_view csv_unguarded(std::string_view field) {
    if (!field.empty() && field.front() == '\'' && needs_guard(field)) field.remove_prefix(1);
    return field;
}

std::string csv_field(std::string_view raw) {
    std::string guarded;
    if (needs_guard(raw)) guarded = "'" + std::string(raw);
    const std::string_view text = guarded.empty() ? raw : std::string_view(guarded);
    const bool quote = text.find_first_of(",\"\r\n") != std::string_view::npos ||
                       (!text.empty() && (text.front() == ' ' || text.front() == '\t' || text.back() == ' ' ||
                                          text.back() == '\t'));
    if (!quote) return std::string(text);
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + '"';
}

std::string csv_record(std::initializer_list<std::string_view> fields) {
    std::string out;
    bool first = true;
    for (const auto field : fields) {
        if (!first) out += ',';
        out += csv_field(field);
        first = false;
    }
    return out + "\n";
}

} // namespace qtutor
