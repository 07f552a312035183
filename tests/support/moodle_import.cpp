#include "support/moodle_import.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <libxml/parser.h>

#define PCRE2_CODE_UNIT_WIDTH 8
#include <pcre2.h>

namespace qtutor::testing::moodle {

const Element* Element::child(std::string_view tag) const {
    for (const auto& c : children) {
        if (c.name == tag) return &c;
    }
    return nullptr;
}

std::vector<const Element*> Element::all(std::string_view tag) const {
    std::vector<const Element*> out;
    for (const auto& c : children) {
        if (c.name == tag) out.push_back(&c);
    }
    return out;
}

std::string Element::attribute(std::string_view key) const {
    for (const auto& [k, v] : attributes) {
        if (k == key) return v;
    }
    return {};
}

std::string php_trim(std::string_view s) {
    static constexpr std::string_view blanks{" \t\n\r\0\x0B", 6};
    const auto first = s.find_first_not_of(blanks);
    if (first == std::string_view::npos) return {};
    return std::string(s.substr(first, s.find_last_not_of(blanks) - first + 1));
}

namespace {

struct SaxState {
    Element root;
    std::vector<Element*> open; // the path of open elements
};

void start_element(void* user, const xmlChar* name, const xmlChar** attributes) {
    auto& state = *static_cast<SaxState*>(user);
    Element e;
    e.name = reinterpret_cast<const char*>(name);
    for (auto a = attributes; a != nullptr && a[0] != nullptr; a += 2) {
        e.attributes.emplace_back(reinterpret_cast<const char*>(a[0]), reinterpret_cast<const char*>(a[1]));
    }
    if (state.open.empty()) {
        state.root = std::move(e);
        state.open.push_back(&state.root);
    } else {
        state.open.back()->children.push_back(std::move(e));
        state.open.push_back(&state.open.back()->children.back());
    }
}

void end_element(void* user, const xmlChar*) {
    auto& state = *static_cast<SaxState*>(user);
    if (!state.open.empty()) state.open.pop_back();
}

// core_xml_parser::handle_characterdata: if (($data == '0') || (!empty($data) && trim($data) != '')).
void character_data(void* user, const xmlChar* data, int length) {
    auto& state = *static_cast<SaxState*>(user);
    const std::string piece(reinterpret_cast<const char*>(data), static_cast<std::size_t>(length));
    if (state.open.empty()) return;
    if (piece == "0" || !php_trim(piece).empty()) state.open.back()->text += piece;
}

void quiet(void*, const char*, ...) {}

} // namespace

std::optional<Element> xmlize(std::string_view xml) {
    const std::string data = php_trim(xml);
    xmlSAXHandler sax{};
    sax.startElement = start_element;
    sax.endElement = end_element;
    // PHP's ext/xml sends text, entities and CDATA to one handler.
    sax.characters = character_data;
    sax.ignorableWhitespace = character_data;
    sax.cdataBlock = character_data;
    sax.error = quiet;
    sax.warning = quiet;
    SaxState state;
    xmlParserCtxtPtr ctxt = xmlCreatePushParserCtxt(&sax, &state, nullptr, 0, nullptr);
    if (ctxt == nullptr) throw std::runtime_error("libxml2: no parser context");
    xmlCtxtUseOptions(ctxt, XML_PARSE_NOENT | XML_PARSE_NONET);
    bool ok = true;
    // core_xml_parser::parse: for ($i = 0; $i < strlen($data); $i += 4096) xml_parse($parser, substr($data, $i, 4096)).
    for (std::size_t i = 0; i < data.size() && ok; i += 4096) {
        const std::string chunk = data.substr(i, 4096);
        ok = xmlParseChunk(ctxt, chunk.data(), static_cast<int>(chunk.size()), 0) == 0;
    }
    ok = ok && xmlParseChunk(ctxt, nullptr, 0, 1) == 0 && ctxt->wellFormed;
    xmlFreeParserCtxt(ctxt);
    if (!ok || state.root.name.empty()) return std::nullopt;
    return std::move(state.root);
}

std::string import_text(const Element& parent) {
    const Element* text = parent.child("text");
    return text == nullptr ? std::string() : php_trim(text->text);
}

std::string php_float_string(double value) {
    if (value == 0) return std::signbit(value) ? "-0" : "0";
    // zend_gcvt(value, 14, '.', 'E'): the 14 significant digits of zend_dtoa mode 2, trailing zeros dropped.
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.13e", std::fabs(value));
    const std::string s = buffer;
    std::string digits = s.substr(0, 1) + s.substr(2, 13);
    while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
    const int decpt = std::atoi(s.c_str() + s.find('e') + 1) + 1; // value = 0.digits × 10^decpt
    std::string out = value < 0 ? "-" : "";
    if (decpt < -3 || decpt > 14) {
        out += digits.substr(0, 1) + "." + (digits.size() > 1 ? digits.substr(1) : "0") + "E";
        const int exponent = decpt - 1;
        out += (exponent < 0 ? "-" : "+") + std::to_string(std::abs(exponent));
    } else if (decpt <= 0) {
        out += "0." + std::string(static_cast<std::size_t>(-decpt), '0') + digits;
    } else {
        const auto whole = static_cast<std::size_t>(decpt);
        out += digits.size() <= whole ? digits + std::string(whole - digits.size(), '0')
                                      : digits.substr(0, whole) + "." + digits.substr(whole);
    }
    return out;
}

namespace {

// The regular expressions of question/type/multianswer/questiontype.php (Moodle 4.5),
// as the PHP strings hold them ('\\\\' in PHP source is one escaped backslash here).
const std::string fraction_regex = R"(=|%(-?[0-9]+(?:[.,][0-9]*)?)%)";                  // ANSWER_ALTERNATIVE_FRACTION_REGEX
const std::string answer_regex = R"(.+?(?<!\\|&|&amp;)(?=[~#}]|$))";                   // ANSWER_ALTERNATIVE_ANSWER_REGEX
const std::string feedback_regex = R"(.*?(?<!\\)(?=[~}]|$))";                          // ANSWER_ALTERNATIVE_FEEDBACK_REGEX
const std::string alternative_regex =                                                  // ANSWER_ALTERNATIVE_REGEX
    "(" + fraction_regex + ")?(" + answer_regex + ")(#(" + feedback_regex + "))?";
const std::string number_regex = R"(-?(([0-9]+[.,]?[0-9]*|[.,][0-9]+)([eE][-+]?[0-9]+)?))"; // NUMBER_REGEX
const std::string numerical_regex = "^(" + number_regex + ")(:" + number_regex + ")?$";     // NUMERICAL_ALTERNATIVE_REGEX
const std::string type_regex =                                                         // ANSWER_TYPE_DEF_REGEX
    "(NUMERICAL|NM)|(MULTICHOICE|MC)|(MULTICHOICE_V|MCV)|(MULTICHOICE_H|MCH)|"
    "(SHORTANSWER|SA|MW)|(SHORTANSWER_C|SAC|MWC)|"
    "(MULTICHOICE_S|MCS)|(MULTICHOICE_VS|MCVS)|(MULTICHOICE_HS|MCHS)|"
    "(MULTIRESPONSE|MR)|(MULTIRESPONSE_H|MRH)|(MULTIRESPONSE_S|MRS)|(MULTIRESPONSE_HS|MRHS)";
const std::string start_regex = R"(\{([0-9]*):()" + type_regex + "):";                // ANSWER_START_REGEX
const std::string gap_regex = start_regex + "(" + alternative_regex + "(~" + alternative_regex + ")*)\\}"; // ANSWER_REGEX

constexpr int regex_norm = 1;             // ANSWER_REGEX_NORM
constexpr int regex_numerical = 3;        // ANSWER_REGEX_ANSWER_TYPE_NUMERICAL
constexpr int regex_alternatives = 16;    // ANSWER_REGEX_ALTERNATIVES
constexpr int alt_fraction = 1;           // ANSWER_ALTERNATIVE_REGEX_FRACTION
constexpr int alt_percentile = 2;         // ANSWER_ALTERNATIVE_REGEX_PERCENTILE_FRACTION
constexpr int alt_answer = 3;             // ANSWER_ALTERNATIVE_REGEX_ANSWER
constexpr int alt_feedback = 5;           // ANSWER_ALTERNATIVE_REGEX_FEEDBACK
constexpr int numerical_answer = 1;       // NUMERICAL_CORRECT_ANSWER
constexpr int numerical_tolerance = 6;    // NUMERICAL_ABS_ERROR_MARGIN

// preg_match($pattern . '/s', $subject, $groups): the groups of the first match,
// an unset group as nullopt (PHP leaves trailing unset groups out of the array).
class Regex {
public:
    explicit Regex(const std::string& pattern) {
        int error = 0;
        PCRE2_SIZE offset = 0;
        m_code = pcre2_compile(reinterpret_cast<PCRE2_SPTR>(pattern.c_str()), pattern.size(), PCRE2_DOTALL, &error,
                               &offset, nullptr);
        if (m_code == nullptr) throw std::logic_error("PCRE2 does not compile " + pattern);
    }
    Regex(const Regex&) = delete;
    Regex& operator=(const Regex&) = delete;
    ~Regex() { pcre2_code_free(m_code); }

    std::optional<std::vector<std::optional<std::string>>> match(const std::string& subject) const {
        pcre2_match_data* data = pcre2_match_data_create_from_pattern(m_code, nullptr);
        const int rc = pcre2_match(m_code, reinterpret_cast<PCRE2_SPTR>(subject.c_str()), subject.size(), 0, 0, data,
                                   nullptr);
        std::optional<std::vector<std::optional<std::string>>> out;
        if (rc > 0) {
            const PCRE2_SIZE* ovector = pcre2_get_ovector_pointer(data);
            out.emplace();
            for (int i = 0; i < rc; ++i) {
                if (ovector[2 * i] == PCRE2_UNSET) {
                    out->push_back(std::nullopt);
                } else {
                    out->push_back(subject.substr(ovector[2 * i], ovector[2 * i + 1] - ovector[2 * i]));
                }
            }
        }
        pcre2_match_data_free(data);
        return out;
    }

private:
    pcre2_code* m_code = nullptr;
};

std::string group(const std::vector<std::optional<std::string>>& g, int i) {
    return static_cast<std::size_t>(i) < g.size() && g[static_cast<std::size_t>(i)] ? *g[static_cast<std::size_t>(i)]
                                                                                    : std::string();
}

// explode($separator, $text, 2)[1], and implode($glue, explode($separator, $text, 2)).
std::string after_first(const std::string& text, const std::string& separator) {
    return text.substr(text.find(separator) + separator.size());
}

} // namespace

std::vector<Gap> extract_cloze(std::string_view questiontext) {
    static const Regex gap(gap_regex);
    static const Regex alternative("~?" + alternative_regex);
    static const Regex numerical(numerical_regex);
    std::string text(questiontext);
    std::vector<Gap> out;
    for (int position = 1;; ++position) {
        const auto g = gap.match(text);
        if (!g) break;
        Gap wrapped;
        wrapped.defaultmark = group(*g, regex_norm).empty() ? "1" : group(*g, regex_norm);
        wrapped.numerical = !group(*g, regex_numerical).empty();
        std::string remaining = group(*g, regex_alternatives);
        for (;;) {
            const auto a = alternative.match(remaining);
            if (!a) break;
            Alternative alt;
            const std::string percentile = group(*a, alt_percentile);
            // if ('=' == …) 1; else if ($percentile = …) .01 * $percentile; else 0 ("0" is false in PHP).
            if (group(*a, alt_fraction) == "=") {
                alt.fraction = 1;
            } else if (!percentile.empty() && percentile != "0") {
                std::string p = percentile;
                std::replace(p.begin(), p.end(), ',', '.');
                alt.fraction = 0.01 * std::strtod(p.c_str(), nullptr);
            }
            alt.feedback = group(*a, alt_feedback);
            const auto n = wrapped.numerical ? numerical.match(group(*a, alt_answer)) : std::nullopt;
            if (n) {
                alt.answer = group(*n, numerical_answer);
                if (static_cast<std::size_t>(numerical_tolerance) < n->size() && (*n)[numerical_tolerance]) {
                    alt.tolerance = *(*n)[numerical_tolerance];
                }
            } else {
                alt.answer = group(*a, alt_answer);
            }
            wrapped.alternatives.push_back(alt);
            remaining = after_first(remaining, *(*a)[0]);
        }
        out.push_back(wrapped);
        const std::string whole = *(*g)[0];
        text = text.substr(0, text.find(whole)) + "{#" + std::to_string(position) + "}" + after_first(text, whole);
    }
    return out;
}

std::string stored_numerical_answer(const std::string& answer) {
    if (php_trim(answer) == "*") return "*";
    // apply_unit of a plain number (no units here): (float) of it, ',' read as '.'.
    std::string number = answer;
    std::replace(number.begin(), number.end(), ',', '.');
    return php_float_string(std::strtod(number.c_str(), nullptr));
}

namespace {
// core_text::strlen: characters of UTF-8 text.
int utf8_length(const std::string& s) {
    return static_cast<int>(std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}
} // namespace

double question_default_mark(const Element& question) {
    if (question.attribute("type") == "cloze") {
        double sum = 0;
        for (const Gap& gap : extract_cloze(import_text(*question.child("questiontext")))) sum += std::stod(gap.defaultmark);
        return sum;
    }
    const Element* grade = question.child("defaultgrade");
    return grade == nullptr ? 1.0 : std::stod(php_trim(grade->text));
}

int box_size(const Gap& gap) {
    int size = std::max(1, utf8_length(php_trim("")) + 1);
    for (const auto& a : gap.alternatives) {
        const std::string stored = gap.numerical ? stored_numerical_answer(a.answer) : a.answer;
        size = std::max(size, utf8_length(php_trim(stored)));
    }
    return std::min(60, size);
}

double numerical_fraction(const Gap& gap, double response) {
    for (const auto& a : gap.alternatives) {
        const double value = std::strtod(stored_numerical_answer(a.answer).c_str(), nullptr);
        const double tolerance = a.tolerance ? std::fabs(std::strtod(a.tolerance->c_str(), nullptr)) : 0.0;
        if (std::fabs(response - value) <= tolerance + 1e-14) return a.fraction;
    }
    return 0;
}

} // namespace qtutor::testing::moodle
