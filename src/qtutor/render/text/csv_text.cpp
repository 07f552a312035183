#include "qtutor/render/text/csv_text.hpp"

namespace qtutor {

std::string csv_field(std::string_view text) {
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
