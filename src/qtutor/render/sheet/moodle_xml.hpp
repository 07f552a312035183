#pragma once

#include <ostream>
#include <string>
#include <string_view>

#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"

namespace qtutor {

// Writes moodle.xml, a question bank in Moodle's XML import format
// (Question bank → Import → Moodle XML format), one variant at a time, so that
// a roster of any size is never held whole. Each exercise of each variant is
// one question: a scalar or an angle a "numerical" question (the right value
// at fraction 100, the values of the kind's common mistakes at fraction 0 with
// their feedback); a quaternion, vector, matrix or real and vector part a
// "cloze" question with one NUMERICAL gap per component. Tolerances are
// decimal_tolerance under answer_key_policy, so Moodle accepts what `qtutor
// check` accepts for decimals; every gap also has one 0% filler answer, so that
// Moodle sizes every box alike, and a rotation's quaternion is asked, and held,
// in the sign w ≥ 0 the question states (doc/SHEETS.md). Names and category
// paths are in CDATA, which Moodle's xmlize keeps whole. The worked solution is
// the general feedback.
// Questions go into one category per section, below one for the sheet's title.
// Same inputs, same bytes.
class MoodleXmlWriter {
public:
    // Writes the XML declaration and opens <quiz>.
    MoodleXmlWriter(std::ostream& out, SheetHeader header, const PrintOptions& options = {});

    // Appends the questions of one variant. Throws std::logic_error after
    // finish(), and what the renderers throw for bad content.
    void add(const SheetVariant& variant);

    // Closes </quiz>; the stream then holds a whole document. A second call does nothing.
    void finish();

private:
    std::ostream& m_out;
    SheetHeader m_header;
    PrintOptions m_options;
    std::string m_category; // the slug of the last category written
    bool m_finished = false;
};

// A value as Moodle reads it in an answer or a cloze gap: a plain decimal
// without exponent, 12 significant figures (at most 15 places), trailing zeros
// dropped: "0.707106781187", "-14", "0.0005". Throws std::logic_error when not finite.
std::string moodle_number(double value);

// The category of a section's questions: "$course$/top/<title>/<chapter> <section title>",
// each name with '/' doubled and padded at its ends as Moodle's import expects, and
// made valid XML text (not escaped). An empty title gives "qtutor".
std::string moodle_category_path(std::string_view title, const SectionSpec& section);

// The text inside <![CDATA[ ]]> delimiters, with every "]]>" split across two
// CDATA sections, so that no text can end the section early: "a]]>b" gives
// "<![CDATA[a]]]]><![CDATA[>b]]>".
std::string xml_cdata(std::string_view text);

// Text that XML 1.0 can hold: bytes that are not UTF-8, and characters XML
// forbids (control characters other than tab, newline and return, U+FFFE,
// U+FFFF), become U+FFFD. Not escaped.
std::string xml_valid_text(std::string_view text);

} // namespace qtutor
