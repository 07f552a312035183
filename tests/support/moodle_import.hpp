#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

// moodle.xml as Moodle 4.5's import reads it, ported from Moodle's PHP so that
// the tests see what a Moodle site stores, not what a lenient XML parser sees.
namespace qtutor::testing::moodle {

// An element as lib/xmlize.php (core_xml_parser) keeps it: its attributes and
// the character data it was handed, each piece dropped when it is only white
// space (handle_characterdata: kept when trim($data) != '' or $data == '0').
struct Element {
    std::string name;
    std::vector<std::pair<std::string, std::string>> attributes;
    std::string text; // the kept pieces, joined
    std::vector<Element> children;

    const Element* child(std::string_view tag) const;
    std::vector<const Element*> all(std::string_view tag) const;
    std::string attribute(std::string_view key) const;
};

// xmlize($data): trim($data), then PHP's ext/xml parser, which runs on
// libxml2's push parser with entities replaced, fed 4096 bytes at a time as
// core_xml_parser::parse does. The character-data callbacks are libxml2's own
// (text runs, each entity reference alone, CDATA sections), so which pieces
// are only white space is decided exactly as on a Moodle site. Nothing when
// the XML is not well-formed.
std::optional<Element> xmlize(std::string_view xml);

// qformat_xml::import_text: trim() of the <text> child's data.
std::string import_text(const Element& parent);

// PHP's trim() with its default characters " \t\n\r\0\x0B".
std::string php_trim(std::string_view s);

// PHP's (string) of a float with the default precision 14 (zend_gcvt):
// "0.707106781187", "1.0E-5", "-9.9999999999999E+99".
std::string php_float_string(double value);

// One alternative of a cloze gap as qtype_multianswer_extract_question reads it.
struct Alternative {
    double fraction = 0;
    std::string answer;                   // for NUMERICAL, NUMERICAL_CORRECT_ANSWER of the regex
    std::optional<std::string> tolerance; // NUMERICAL_ABS_ERROR_MARGIN, when written
    std::string feedback;
};

struct Gap {
    std::string defaultmark;
    bool numerical = false;
    std::vector<Alternative> alternatives;
};

// qtype_multianswer_extract_question (question/type/multianswer/questiontype.php):
// every {…} gap of a question text, in order, with Moodle's own regular
// expressions (ANSWER_REGEX, ANSWER_ALTERNATIVE_REGEX, NUMERICAL_ALTERNATIVE_REGEX)
// run by PCRE2, the engine of PHP's preg_match.
std::vector<Gap> extract_cloze(std::string_view questiontext);

// The default mark Moodle gives an imported question: for a cloze question the
// sum of its gaps' marks (qformat_xml::import_multianswer keeps the one
// qtype_multianswer_extract_question adds up and reads no <defaultgrade>); for
// any other, import_headers' <defaultgrade>, 1 when it is absent.
double question_default_mark(const Element& question);

// A NUMERICAL answer's text as Moodle stores it: qtype_numerical::save_question_options
// sets answer to apply_unit() of it, a float, and the database layer writes a
// float into a text column as "$value" (normalise_value): php_float_string.
std::string stored_numerical_answer(const std::string& answer);

// The size of a gap's box for an empty response, without the random part:
// qtype_multianswer_textfield_renderer::subquestion computes
// max(1, strlen(trim(response)) + 1, strlen(trim(answer)) of every answer as
// stored), then adds rand(0, size * 0.15) and caps at 60.
int box_size(const Gap& gap);

// The fraction Moodle's numerical subquestion gives a response: that of the
// first answer whose interval [answer − tolerance, answer + tolerance] holds it
// (qtype_numerical_question::get_matching_answer), 0 when none does.
double numerical_fraction(const Gap& gap, double response);

} // namespace qtutor::testing::moodle
