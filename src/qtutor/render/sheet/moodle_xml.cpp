#include "qtutor/render/sheet/moodle_xml.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/base/utf8.hpp"
#include "qtutor/core/check/mistakes.hpp"
#include "qtutor/render/print/answer_display.hpp"
#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/render/text/html_text.hpp"
#include "qtutor/catalog/mistake_catalog.hpp"
#include "qtutor/catalog/phrase_source.hpp"
#include "qtutor/render/solution/prompt_renderer.hpp"

namespace qtutor {

namespace {

// Moodle's default penalty for each wrong try in adaptive mode.
constexpr const char* penalty = "0.3333333";
// Moodle keeps question names to 255 characters; ours stay below.
constexpr std::size_t max_name_bytes = 240;

// User text (titles, names, ids) for HTML inside the XML.
std::string user_html(std::string_view text) { return html_text(xml_valid_text(text)); }

// TeX for Moodle's MathJax filter: \( … \) around it, HTML-escaped (a matrix's & included).
std::string tex_html(std::string_view tex) { return "\\(" + html_text(tex) + "\\)"; }

// <tag format="html"><text>…</text></tag>, the HTML in CDATA (empty: no CDATA).
std::string html_field(std::string_view tag, std::string_view html, std::string_view pad) {
    return fmt::format("{}<{} format=\"html\">\n{}  <text>{}</text>\n{}</{}>\n", pad, tag, pad,
                       html.empty() ? std::string() : xml_cdata(html), pad, tag);
}

// A UTF-8 string cut to at most `limit` bytes at a character boundary.
std::string cut_utf8(std::string text, std::size_t limit) {
    if (text.size() <= limit) return text;
    std::size_t end = 0;
    while (end < text.size()) {
        const std::size_t next = end + decode_utf8(text, end).size;
        if (next > limit) break;
        end = next;
    }
    text.resize(end);
    return text + "\u2026";
}

// Renders the exercise texts as HTML with math for Moodle's MathJax (TeX filter) in \( … \).
class MoodleHtml {
public:
    explicit MoodleHtml(const PrintOptions& options) : m_options(options) {
        m_options.latex_breaks = false; // MathJax does not know \allowbreak
    }

    std::string latex(const Expr& e) const { return print(e, Syntax::Latex, m_options); }
    std::string math(const Expr& e) const { return tex_html(latex(e)); }

    // The prompt wording with every placeholder as math; words HTML-escaped.
    std::string prompt(const Exercise& exercise) const {
        const std::string_view wording = prompt_template(exercise);
        std::string out;
        std::size_t pos = 0;
        // content_catalog has checked that braces pair up and name known placeholders.
        while (pos < wording.size()) {
            const std::size_t open = wording.find('{', pos);
            out += html_text(wording.substr(pos, open == std::string_view::npos ? std::string_view::npos : open - pos));
            if (open == std::string_view::npos) break;
            const std::size_t close = wording.find('}', open);
            if (close == std::string_view::npos) throw std::logic_error("prompt: '{' without '}'");
            out += math(prompt_operand(exercise.problem, wording.substr(open + 1, close - open - 1)));
            pos = close + 1;
        }
        return out;
    }

    // A section rule (LaTeX words with $…$ math, content/sections.json) as HTML.
    static std::string rule(const std::string& latex) {
        std::string out;
        std::size_t pos = 0;
        bool in_math = false;
        while (pos <= latex.size()) {
            const std::size_t dollar = latex.find('$', pos);
            const std::string piece = latex.substr(pos, dollar == std::string::npos ? std::string::npos : dollar - pos);
            out += in_math ? tex_html(piece) : html_text(piece);
            if (dollar == std::string::npos) break;
            in_math = !in_math;
            pos = dollar + 1;
        }
        return out;
    }

    // The worked solution: the steps as an ordered list (substeps nested), each
    // its phrase and its formula on a line of its own, then the answer and the notes.
    std::string solution(const Solution& s) {
        m_out.clear();
        if (!s.steps.empty()) list(s.steps);
        m_out += "<p><strong>Answer:</strong> " + math(answer_expression(s.answer)) + "</p>\n";
        for (const auto& note : s.notes) {
            m_out += "<p><em>Note:</em> " + body(note) + "</p>\n";
            if (!note.substeps.empty()) list(note.substeps);
        }
        return m_out;
    }

private:
    std::string body(const Step& s) const {
        const std::string phrase = html_text(step_phrase(catalog_phrase, s.phrase));
        if (!s.math) return phrase;
        return phrase.empty() ? math(s.math) : phrase + "<br>\n" + math(s.math);
    }

    void list(const std::vector<Step>& steps) {
        m_out += "<ol>\n";
        for (const auto& s : steps) {
            m_out += "<li>" + body(s);
            if (!s.substeps.empty()) {
                m_out += "\n";
                list(s.substeps);
            }
            m_out += "</li>\n";
        }
        m_out += "</ol>\n";
    }

    PrintOptions m_options;
    std::string m_out;
};

// The 0% alternative of every cloze gap that makes every box the same width.
// Moodle sizes a gap's box to the longest of its answers as stored
// (question/type/multianswer/renderer.php, qtype_multianswer_textfield_renderer),
// and stores a numerical answer as PHP's string of the float it parsed
// (precision 14): at most 20 characters, "-1.2345678901234E+18". This one is 20
// characters as written and as stored, so it is always the longest and the box
// says nothing about the answer. −10¹⁰⁰ is no answer of the chapter, and gap()
// keeps every right answer's interval far from it.
constexpr const char* gap_width_filler = "-9.9999999999999E+99";
constexpr double gap_value_limit = 1e90;

// One cloze gap: {weight:NUMERICAL:=value:tolerance~%0%filler:0}, the right
// answer first (Moodle grades by the first answer whose interval holds the
// response). Numbers only: nothing in them needs Moodle's escapes of } # ~ / " \.
std::string gap(int weight, const Number& value, double tolerance) {
    if (!(std::fabs(value.to_double()) + tolerance < gap_value_limit)) {
        throw std::logic_error("cloze gap: a value too large for Moodle's fixed-width boxes");
    }
    return fmt::format("{{{}:NUMERICAL:={}:{}~%0%{}:0}}", weight, moodle_number(value.to_double()),
                       moodle_number(tolerance), gap_width_filler);
}

// The left side of "name = value" (a Chain), or nothing.
Expr left_side(const Expr& e) {
    if (e && e->kind == ExprKind::Chain && e->children.size() >= 2) return e->children.front();
    return {};
}

// "\(name =\) " before the gaps of a value named in the answer's display.
std::string label(const Expr& name, const MoodleHtml& html) {
    if (!name) return {};
    return tex_html(html.latex(name) + " =") + " ";
}

// A rotation's quaternion in the sign its question asks for: w ≥ 0, and when
// w = 0 the first nonzero component positive. It is q or −q, both of which
// `qtutor check` accepts for these kinds (accept_negated), so the two agree;
// a gap cannot accept either sign, as each gap is graded alone.
std::vector<Number> in_stated_sign(const std::vector<Number>& q) {
    const auto first = std::find_if(q.begin(), q.end(), [](const Number& c) { return c.sign() != 0; });
    if (first == q.end() || first->sign() > 0) return q;
    std::vector<Number> negated;
    for (const auto& c : q) negated.push_back(-c);
    return negated;
}

// A half turn's axis is right either way; Moodle's boxes take one: the axis whose
// first nonzero component is positive, as the question says.
bool is_half_turn(const Answer& answer) {
    return answer.shape == AnswerShape::AxisAngle && answer.values.at(3) == Number(180);
}
std::vector<Number> half_turn_axis_stated(const std::vector<Number>& values) {
    std::vector<Number> axis = in_stated_sign(std::vector<Number>(values.begin(), values.begin() + 3));
    axis.push_back(values.at(3));
    return axis;
}

// Whether a question asks for the quaternion in_stated_sign.
bool asks_stated_sign(const CheckPolicy& policy, AnswerShape shape) {
    return policy.accept_negated && shape == AnswerShape::Quaternion;
}

// The names before '=' of a two-part answer's display (parts: a and v⃗; axis-angle: v̂ and θ),
// or empty ones.
std::pair<Expr, Expr> names_of_two_parts(const Answer& answer) {
    if (answer.display && answer.display->kind == ExprKind::List && answer.display->children.size() == 2) {
        return {left_side(answer.display->children[0]), left_side(answer.display->children[1])};
    }
    return {};
}

// The answer line of a cloze question: the answer's names and brackets as the
// chapter writes them, a gap for each component.
std::string cloze_answer(const Answer& answer, int points, const CheckPolicy& policy, const MoodleHtml& html) {
    const std::vector<Number> v = asks_stated_sign(policy, answer.shape) ? in_stated_sign(answer.values)
                                  : is_half_turn(answer)                 ? half_turn_axis_stated(answer.values)
                                                                         : answer.values;
    if (!splits_into_whole_points(answer.shape, points)) {
        throw std::logic_error("cloze_answer: points that do not split into whole points for each box");
    }
    // Each box worth its component's share of the points, so Moodle's mark (the sum) is the sheet's.
    // One tolerance for every box, from the size of the whole answer, as `qtutor check` judges it.
    // Axis-angle's axis and angle each have their own, as `qtutor check` judges them.
    const bool axis_angle = answer.shape == AnswerShape::AxisAngle;
    const std::span<const Number> all(v);
    const double tolerance = axis_angle ? decimal_tolerance(AnswerShape::Vector, all.first(3), policy)
                                        : decimal_tolerance(answer.shape, v, policy);
    const double angle_tolerance = axis_angle ? decimal_tolerance(AnswerShape::Angle, all.last(1), policy) : tolerance;
    auto g = [&](std::size_t i) {
        return gap(component_points(answer.shape, i, points), v.at(i), axis_angle && i == 3 ? angle_tolerance : tolerance);
    };
    switch (answer.shape) {
    case AnswerShape::Quaternion:
        return "<p>" + label(left_side(answer.display), html) + "[ " + g(0) + " , " + g(1) + " , " + g(2) + " , " +
               g(3) + " ]</p>\n";
    case AnswerShape::Vector:
        return "<p>" + label(left_side(answer.display), html) + "( " + g(0) + " , " + g(1) + " , " + g(2) + " )</p>\n";
    case AnswerShape::Parts: {
        const auto [real_name, vector_name] = names_of_two_parts(answer);
        return "<p>Real part: " + label(real_name, html) + g(0) + "</p>\n<p>Vector part: " +
               label(vector_name, html) + "( " + g(1) + " , " + g(2) + " , " + g(3) + " )</p>\n";
    }
    case AnswerShape::AxisAngle: {
        const auto [axis_name, angle_name] = names_of_two_parts(answer);
        return "<p>Axis: " + label(axis_name, html) + "( " + g(0) + " , " + g(1) + " , " + g(2) + " )</p>\n<p>Angle: " +
               label(angle_name, html) + g(3) + " degrees</p>\n";
    }
    case AnswerShape::Matrix: {
        std::string out = "<p>" + label(left_side(answer.display), html) + "</p>\n<table>\n";
        for (std::size_t row = 0; row < 3; ++row) {
            out += "<tr>";
            for (std::size_t column = 0; column < 3; ++column) out += "<td>" + g(3 * row + column) + "</td>";
            out += "</tr>\n";
        }
        return out + "</table>\n";
    }
    case AnswerShape::Scalar:
    case AnswerShape::Angle: break;
    }
    throw std::logic_error("cloze_answer: a one-value answer is a numerical question");
}

// <answer> of a numerical question.
std::string numerical_answer(int fraction, const Number& value, AnswerShape shape, const CheckPolicy& policy,
                             std::string_view feedback) {
    return fmt::format("    <answer fraction=\"{}\" format=\"moodle_auto_format\">\n"
                       "      <text>{}</text>\n"
                       "{}"
                       "      <tolerance>{}</tolerance>\n"
                       "    </answer>\n",
                       fraction, moodle_number(value.to_double()), html_field("feedback", feedback, "      "),
                       moodle_number(decimal_tolerance(shape, std::span(&value, 1), policy)));
}

// The 0-fraction answers: the values the kind's common mistakes give, when they
// have the answer's shape and lie outside the right answer's interval (an
// earlier answer wins in Moodle, so an overlap could never show its feedback).
std::string mistake_answers(const Solution& solution, const CheckPolicy& policy) {
    std::vector<Mistake> mistakes;
    try {
        mistakes = common_mistakes(solution.problem);
    } catch (const Error&) {
        return {}; // solved already, so this does not happen; no mistakes to name then
    }
    const Number& right = solution.answer.values.at(0);
    std::string out;
    // The intervals written so far, as (value, tolerance).
    std::vector<std::pair<double, double>> taken{{right.to_double(), decimal_tolerance(solution.answer.shape, std::span(&right, 1), policy)}};
    for (const auto& m : mistakes) {
        if (m.shape != solution.answer.shape || m.values.size() != 1) continue;
        const double value = m.values[0].to_double();
        const double tolerance = decimal_tolerance(m.shape, m.values, policy);
        const bool overlaps = std::any_of(taken.begin(), taken.end(), [&](const std::pair<double, double>& t) {
            return std::fabs(value - t.first) <= tolerance + t.second;
        });
        if (overlaps || !has_mistake_text(m.key)) continue;
        taken.emplace_back(value, tolerance);
        const MistakeText text = mistake_text(m.key);
        out += numerical_answer(0, m.values[0], m.shape, policy,
                                "<p><strong>" + html_text(text.name) + "</strong>: " + html_text(text.feedback) + "</p>");
    }
    return out;
}

// Moodle's escape of a name inside a category path: '/' doubled, a space before
// a leading and after a trailing '/'.
std::string category_name(std::string_view name) {
    std::string out;
    for (const char c : name) out += c == '/' ? std::string("//") : std::string(1, c);
    if (!out.empty() && out.front() == '/') out.insert(out.begin(), ' ');
    if (!out.empty() && out.back() == '/') out.push_back(' ');
    return out;
}

} // namespace

std::string moodle_number(double value) {
    if (!std::isfinite(value)) throw std::logic_error("moodle_number: the value is not finite");
    int places = 15;
    if (value != 0) places = std::clamp(11 - static_cast<int>(std::floor(std::log10(std::fabs(value)))), 0, 15);
    std::string out = fmt::format("{:.{}f}", value, places);
    if (out.find('.') != std::string::npos) {
        while (out.back() == '0') out.pop_back();
        if (out.back() == '.') out.pop_back();
    }
    return out == "-0" ? "0" : out;
}

std::string moodle_category_path(std::string_view title, const SectionSpec& section) {
    const std::string top = title.empty() ? std::string("qtutor") : xml_valid_text(title);
    return "$course$/top/" + category_name(top) + "/" + category_name(section.chapter + " " + section.title);
}

std::string xml_cdata(std::string_view text) {
    std::string out = "<![CDATA[";
    std::size_t pos = 0;
    for (std::size_t end; (end = text.find("]]>", pos)) != std::string_view::npos; pos = end + 2) {
        // "]]" closes this section; ">" opens the next.
        out.append(text.substr(pos, end + 2 - pos));
        out += "]]><![CDATA[";
    }
    out.append(text.substr(pos));
    return out + "]]>";
}

std::string xml_valid_text(std::string_view text) {
    static const std::string replacement = "\uFFFD";
    std::string out;
    out.reserve(text.size());
    for_each_codepoint(text, [&](const Utf8Char& c, std::size_t at) {
        const char32_t code = c.code;
        const bool allowed =
            c.valid && (code >= 0x20 || code == 0x09 || code == 0x0A || code == 0x0D) && code != 0xFFFE && code != 0xFFFF;
        if (allowed) {
            out.append(text.substr(at, c.size));
        } else {
            out += replacement;
        }
    });
    return out;
}

MoodleXmlWriter::MoodleXmlWriter(std::ostream& out, SheetHeader header, const PrintOptions& options)
    : m_out(out), m_header(std::move(header)), m_options(options) {
    m_out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<quiz>\n";
}

void MoodleXmlWriter::add(const SheetVariant& variant) {
    if (m_finished) throw std::logic_error("MoodleXmlWriter::add after finish");
    MoodleHtml html(m_options);
    // The variant is written whole or, when an item throws, not at all.
    std::string text;
    for (const auto& item : variant.items) {
        const Exercise& exercise = item.exercise;
        const Solution& solution = item.solution;
        const std::string slug = item_section(exercise);
        const SectionSpec& spec = section(slug);
        if (slug != m_category) {
            // Moodle puts the questions that follow into this category, making it when missing.
            const std::string info = "<p>" + user_html(m_header.title) + "</p>\n<p>Section " + html_text(spec.chapter) +
                                     ", " + html_text(spec.title) + ": " + MoodleHtml::rule(spec.rule.latex) + "</p>";
            // Names and paths in CDATA: Moodle's xmlize drops a piece of text that is only
            // white space, such as the space between two escaped characters.
            text += "  <question type=\"category\">\n    <category>\n      <text>" +
                    xml_cdata(moodle_category_path(m_header.title, spec)) + "</text>\n    </category>\n" +
                    html_field("info", info, "    ") + "  </question>\n";
            m_category = slug;
        }

        std::string name = spec.chapter + " " + exercise.id;
        if (variant.student) {
            std::string who = variant.student->id;
            if (!variant.student->name.empty()) who += " " + variant.student->name;
            name = cut_utf8(xml_valid_text(who), max_name_bytes - name.size() - 2) + ": " + name;
        }
        const CheckPolicy policy = answer_key_policy(solution, m_header.rules);
        const AnswerShape shape = solution.answer.shape;
        const bool numerical = answer_value_count(shape) == 1;

        std::string question_text = "<p>" + html.prompt(exercise) + "</p>\n";
        if (shape == AnswerShape::Angle) question_text += "<p>Give the angle in degrees, as a decimal number.</p>\n";
        question_text += "<p>Answer with decimals of at least " + std::to_string(policy.significant_figures) +
                         " significant figures (write \\(\\frac{\\sqrt{2}}{2}\\) as 0.707).</p>\n";
        if (is_half_turn(solution.answer)) {
            question_text += "<p>For a half turn (180°) the axis and its negative are both right: give the one whose "
                             "first nonzero component is positive.</p>\n";
        }
        if (asks_stated_sign(policy, shape)) {
            question_text += "<p>\\(q\\) and \\(-q\\) are the same rotation, so give the one with \\(w \\ge 0\\) "
                             "(when \\(w = 0\\), the one whose first nonzero component is positive): if yours has "
                             "\\(w &lt; 0\\), negate all four components.</p>\n";
        }
        if (!numerical) question_text += cloze_answer(solution.answer, item.points, policy, html);

        text += fmt::format("  <question type=\"{}\">\n", numerical ? "numerical" : "cloze");
        text += "    <name>\n      <text>" + xml_cdata(name) + "</text>\n    </name>\n";
        text += html_field("questiontext", question_text, "    ");
        text += html_field("generalfeedback", html.solution(solution), "    ");
        // A cloze question's mark is the sum of its boxes' (Moodle ignores defaultgrade there).
        if (numerical) text += fmt::format("    <defaultgrade>{}</defaultgrade>\n", item.points);
        text += fmt::format("    <penalty>{}</penalty>\n    <hidden>0</hidden>\n", penalty);
        if (numerical) {
            text += numerical_answer(100, solution.answer.values.at(0), shape, policy, "");
            text += mistake_answers(solution, policy);
            // No units: the question text asks for a plain number.
            text += "    <unitgradingtype>0</unitgradingtype>\n    <unitpenalty>0.1000000</unitpenalty>\n"
                    "    <showunits>3</showunits>\n    <unitsleft>0</unitsleft>\n";
        }
        text += "  </question>\n";
    }
    m_out << text;
}

void MoodleXmlWriter::finish() {
    if (m_finished) return;
    m_finished = true;
    m_out << "</quiz>\n";
    m_out.flush();
}

} // namespace qtutor
