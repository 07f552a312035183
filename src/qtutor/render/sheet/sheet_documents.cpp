#include "qtutor/render/sheet/sheet_documents.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "qtutor/core/base/utf8.hpp"
#include "qtutor/core/generate/generator_spec.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/render/print/answer_display.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/catalog/phrase_catalog.hpp"
#include "qtutor/render/solution/html_renderer.hpp"
#include "qtutor/render/text/html_text.hpp"
#include "qtutor/render/sheet/katex_assets.hpp"
#include "qtutor/render/solution/latex_renderer.hpp"
#include "qtutor/render/text/latex_text.hpp"
#include "qtutor/render/solution/markdown_renderer.hpp"
#include "qtutor/render/text/markdown_text.hpp"
#include "qtutor/render/solution/prompt_renderer.hpp"
#include "qtutor/render/key/policy_text.hpp"
#include "qtutor/render/picture/sheet_pictures.hpp"
#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/web_module/web_module.hpp"

namespace qtutor {

namespace {

using nlohmann::json;

enum class Document { Worksheet, AnswerKey };

bool is_control(char c) { return (static_cast<unsigned char>(c) < 0x20) || c == 0x7F; }

// The text with every byte that does not belong to a well-formed UTF-8
// character (a roster saved as Latin-1) replaced, and control characters
// (TeX rejects most; a blank line would end a paragraph) made spaces.
std::string clean_text(std::string_view text, std::string_view replacement) {
    std::string out;
    for_each_codepoint(text, [&](const Utf8Char& c, std::size_t at) {
        if (!c.valid) {
            out += replacement;
        } else if (c.size == 1 && is_control(text[at])) {
            out += ' ';
        } else {
            out.append(text.substr(at, c.size));
        }
    });
    return out;
}

// Letters of the scripts written right to left: Hebrew, Arabic, Syriac, Thaana,
// N'Ko, Samaritan, Mandaic and their presentation forms.
bool is_right_to_left(char32_t c) {
    return (c >= 0x0590 && c <= 0x08FF) || (c >= 0xFB1D && c <= 0xFDFF) || (c >= 0xFE70 && c <= 0xFEFF);
}

bool is_greek(char32_t c) { return (c >= 0x0370 && c <= 0x03FF) || (c >= 0x1F00 && c <= 0x1FFF); }

// User text for LaTeX: clean_text, latex_text, and also the characters T1
// fonts would turn into something else (' and ` into curly quotes, -- into a
// dash, ,, into a low quote), so that the PDF shows the text as written. Greek
// letters stay letters of a name (latex_text would set θ and π as math), and a
// right-to-left run (with the spaces between its words) goes into \qtrtl, so
// that LuaLaTeX sets it right to left.
std::string latex_user_text(const std::string& raw) {
    const std::string text = clean_text(raw, "?");
    std::string out;
    std::string run;    // words for latex_text
    std::string rtl;    // a right-to-left run, as written
    std::string spaces; // spaces after it, which are its own if more of it follows
    const auto flush = [&] {
        out += latex_text(run);
        run.clear();
    };
    for_each_codepoint(text, [&](const Utf8Char& c, std::size_t at) {
        const std::string_view bytes = std::string_view(text).substr(at, c.size);
        if (is_right_to_left(c.code)) {
            flush();
            rtl += spaces + std::string(bytes);
            spaces.clear();
            return;
        }
        if (!rtl.empty()) {
            if (c.code == ' ') {
                spaces += ' ';
                return;
            }
            out += "\\qtrtl{" + rtl + "}";
            rtl.clear();
            run += spaces;
            spaces.clear();
        }
        switch (c.code) {
        case '\'': flush(); out += "\\textquotesingle{}"; break;
        case '`': flush(); out += "\\textasciigrave{}"; break;
        case '-': flush(); out += "-{}"; break;
        case ',': flush(); out += ",{}"; break;
        default:
            if (is_greek(c.code)) {
                flush();
                out += bytes;
            } else {
                run += bytes;
            }
            break;
        }
    });
    if (!rtl.empty()) out += "\\qtrtl{" + rtl + "}";
    run += spaces;
    flush();
    return out;
}

// User text for Markdown: clean_text, markdown_inline_text, and # (a heading when a
// template puts the text at the start of a line), a leading list or
// heading-underline marker, and what pandoc's smart punctuation would change
// (' and " into curly quotes, -- into a dash, ... into an ellipsis). CommonMark
// and pandoc show a backslash-escaped punctuation character as itself.
std::string markdown_user_text(const std::string& text) {
    std::string out;
    for (const char c : markdown_inline_text(clean_text(text, "\uFFFD"))) {
        const bool repeated = !out.empty() && out.back() == c && (c == '-' || c == '.');
        if (c == '#' || c == '\'' || c == '"' || repeated) out += '\\';
        out += c;
    }
    if (!out.empty() && (out.front() == '-' || out.front() == '+' || out.front() == '=')) out.insert(0, "\\");
    // "1. " or "1) " at the start would begin an ordered list ("5.a" would not).
    const std::size_t digits = out.find_first_not_of("0123456789");
    if (digits > 0 && digits != std::string::npos && (out[digits] == '.' || out[digits] == ')') &&
        (digits + 1 == out.size() || out[digits + 1] == ' ')) {
        out.insert(digits, "\\");
    }
    return out;
}

// User text for HTML: clean_text (a control character would make the page
// invalid), then html_text, so that it is shown as written and never read as markup.
std::string html_user_text(const std::string& text) { return html_text(clean_text(text, "\uFFFD")); }

// {{x}} in a template: user text made safe for the format.
TemplateSet::Escape escape_for(DocumentFormat format) {
    if (format == DocumentFormat::Latex) return latex_user_text;
    if (format == DocumentFormat::Html) return html_user_text;
    return markdown_user_text;
}

std::string template_name(DocumentFormat format, std::string_view document) {
    const char* folder = format == DocumentFormat::Latex ? "tex/" : format == DocumentFormat::Html ? "html/" : "md/";
    return std::string(folder) + std::string(document) + ".mustache";
}

// A string member, or null (false in a template) when empty.
json text_or_null(const std::string& text) { return text.empty() ? json(nullptr) : json(text); }

const char* points_word(int points) { return points == 1 ? "point" : "points"; }

int step_count(const std::vector<Step>& steps) {
    int count = 0;
    for (const auto& s : steps) count += 1 + step_count(s.substeps);
    return count;
}

// The section rule in the format: LaTeX as written in content/sections.json;
// Markdown keeps its $…$ math and escapes the words between; HTML escapes the
// words and makes each $…$ an html_math_tex element.
std::string rule_text(const SectionSpec& section, DocumentFormat format) {
    if (format == DocumentFormat::Latex) return section.rule.latex;
    std::string out;
    const std::string& latex = section.rule.latex;
    std::size_t pos = 0;
    bool in_math = false;
    while (pos <= latex.size()) {
        const std::size_t dollar = latex.find('$', pos);
        const std::string piece = latex.substr(pos, dollar == std::string::npos ? std::string::npos : dollar - pos);
        if (format == DocumentFormat::Html) {
            out += in_math ? html_math_tex(piece) : html_text(piece);
        } else {
            out += in_math ? markdown_math(piece) : markdown_text(piece);
        }
        if (dollar == std::string::npos) break;
        in_math = !in_math;
        pos = dollar + 1;
    }
    return out;
}

std::string math(const Expr& e, DocumentFormat format, const PrintOptions& options) {
    if (format == DocumentFormat::Html) return html_math(e, options);
    if (format == DocumentFormat::Latex) return "$" + print(e, Syntax::Latex, options) + "$";
    return markdown_formula(e, options);
}

json item_data(const SolvedExercise& item, int number, Document document, DocumentFormat format,
               const PrintOptions& options) {
    const PromptSyntax syntax = format == DocumentFormat::Latex ? PromptSyntax::Latex
                                : format == DocumentFormat::Html  ? PromptSyntax::Html
                                                                  : PromptSyntax::Markdown;
    json out;
    out["number"] = number;
    out["id"] = item.exercise.id;
    out["kind"] = std::string(kind_info(item.exercise.problem.kind).name);
    out["points"] = item.points;
    out["points_word"] = points_word(item.points);
    out["prompt"] = render_prompt(item.exercise, syntax, options);
    // Room to work: a line per step of the worked solution, within reason.
    out["work_lines"] = std::clamp(2 + step_count(item.solution.steps), 4, 14);
    if (document == Document::AnswerKey) {
        out["answer"] = math(answer_expression(item.solution.answer), format, options);
        out["solution"] = format == DocumentFormat::Latex ? render_latex_fragment(item.solution, options)
                          : format == DocumentFormat::Html  ? render_html_fragment(item.solution, options)
                                                            : render_markdown_fragment(item.solution, options);
    }
    return out;
}

// Consecutive items of one section form a group; numbers run across the sheet.
// With `rules` false (an exam's worksheet) no section prints its rule.
json sections_data(const SheetVariant& variant, Document document, DocumentFormat format, bool rules,
                   const PrintOptions& options) {
    json sections = json::array();
    std::string current;
    int number = 0;
    for (const auto& item : variant.items) {
        const std::string slug = item_section(item.exercise);
        if (sections.empty() || slug != current) {
            const SectionSpec& spec = section(slug);
            sections.push_back({{"number", spec.chapter},
                                {"slug", spec.slug},
                                {"title", spec.title},
                                {"rule", rules ? json(rule_text(spec, format)) : json(nullptr)},
                                {"items", json::array()}});
            current = slug;
        }
        sections.back()["items"].push_back(item_data(item, ++number, document, format, options));
    }
    return sections;
}

// The teacher's header: title, school, course, date, header_line.
json header_data(const SheetHeader& header) {
    std::string header_line;
    for (const std::string* part : {&header.school, &header.course, &header.date}) {
        if (!part->empty()) header_line += (header_line.empty() ? "" : " \u2014 ") + *part;
    }
    json out;
    out["title"] = text_or_null(header.title);
    out["school"] = text_or_null(header.school);
    out["course"] = text_or_null(header.course);
    out["date"] = text_or_null(header.date);
    out["header_line"] = text_or_null(header_line);
    return out;
}

// Everything a worksheet or an answer key template can name (templates/README.md).
json variant_data(const SheetHeader& header, const SheetVariant& variant, Document document, DocumentFormat format,
                  const PrintOptions& options) {
    const int count = static_cast<int>(variant.items.size());
    int total = 0;
    for (const SolvedExercise& item : variant.items) total += item.points;
    json out = header_data(header);
    out["has_student"] = variant.student.has_value();
    if (variant.student) {
        out["student_id"] = text_or_null(variant.student->id);
        out["student_name"] = text_or_null(variant.student->name);
    }
    out["seed"] = std::to_string(variant.seed);
    out["exercise_count"] = count;
    out["total_points"] = total;
    out["total_points_word"] = points_word(total);
    out["answer_key"] = document == Document::AnswerKey;
    // How to answer, from the numbers the checker uses: the sheet's rules, which every item's key carries.
    out["answering"] = answering_policy(header.rules);
    const bool exam_worksheet = header.exam && document == Document::Worksheet;
    out["exam_instructions"] = exam_worksheet ? json(std::string(phrase("sheet.exam_instructions"))) : json(nullptr);
    out["sections"] = sections_data(variant, document, format, !exam_worksheet, options);
    out["has_pictures"] = false;
    if (document == Document::AnswerKey && header.pictures) add_item_pictures(out, variant, format);
    if (format == DocumentFormat::Html) {
        // Inline, so that one page alone renders its math offline.
        out["katex_style"] = katex_style();
        out["katex_script"] = std::string(katex_script());
    }
    return out;
}

// JSON to inline in <script type="application/json">: every < (only ever inside a
// string) as \u003c, so that no "</script" or "<!--" can end or change the element.
std::string script_json(const json& value) {
    const std::string text = value.dump(-1, ' ', false, json::error_handler_t::replace);
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        if (c == '<') {
            out += "\\u003c";
        } else {
            out += c;
        }
    }
    return out;
}

// The localStorage entry of a page's answers, one per page, sheet and variant:
// "qtutor-practice:TITLE:STUDENT:SEED" (or qtutor-homework:), so that two
// students' pages opened in one browser never share their answers.
std::string storage_key(std::string_view page, const SheetHeader& header, const SheetVariant& variant) {
    return "qtutor-" + std::string(page) + ":" + header.title + ":" + (variant.student ? variant.student->id : "") + ":" +
           std::to_string(variant.seed);
}

} // namespace

const char* const practice_pages_unavailable =
    "this qtutor was built without the WebAssembly module; install emscripten (scripts/install-deps --tests) and rebuild";

bool practice_pages_available() { return !web_module::script().empty(); }

std::string render_practice_page(const SheetHeader& header, const SheetVariant& variant, const TemplateSet& templates,
                                 const PrintOptions& options) {
    if (!practice_pages_available()) throw Error(practice_pages_unavailable);
    json data = variant_data(header, variant, Document::Worksheet, DocumentFormat::Html, options);
    // Each exercise's item of the JSON key, as the key writes it (the same numbers).
    int number = 0;
    for (json& section : data["sections"]) {
        for (json& item : section["items"]) {
            item["item_json"] = script_json(
                answer_key_item(variant.items.at(static_cast<std::size_t>(number)), number + 1, options, header.rules));
            ++number;
        }
    }
    // The page's progress in localStorage, one entry per sheet and variant.
    data["storage_key"] = storage_key("practice", header, variant);
    data["web_module_script"] = std::string(web_module::script());
    return templates.render("html/practice.mustache", data, escape_for(DocumentFormat::Html));
}

std::string render_worksheet(const SheetHeader& header, const SheetVariant& variant, DocumentFormat format,
                             const TemplateSet& templates, const PrintOptions& options) {
    json data = variant_data(header, variant, Document::Worksheet, format, options);
    if (format == DocumentFormat::Html) {
        // Homework in the browser: answer boxes kept in localStorage, the module (when
        // built in) for their "Read as", and no answer of the key anywhere.
        data["storage_key"] = storage_key("homework", header, variant);
        data["has_web_module"] = practice_pages_available();
        if (practice_pages_available()) data["web_module_script"] = std::string(web_module::script());
    }
    return templates.render(template_name(format, "worksheet"), data, escape_for(format));
}

std::string render_answer_key(const SheetHeader& header, const SheetVariant& variant, DocumentFormat format,
                              const TemplateSet& templates, const PrintOptions& options) {
    return templates.render(template_name(format, "answer-key"),
                            variant_data(header, variant, Document::AnswerKey, format, options), escape_for(format));
}

ClassKey::ClassKey(DocumentFormat format, const PrintOptions& options) : m_format(format), m_options(options) {
    if (format == DocumentFormat::Html) throw std::invalid_argument("ClassKey: no HTML class key");
}

void ClassKey::add(const SheetVariant& variant) {
    json entry;
    entry["has_student"] = variant.student.has_value();
    if (variant.student) {
        entry["student_id"] = text_or_null(variant.student->id);
        entry["student_name"] = text_or_null(variant.student->name);
    }
    entry["seed"] = std::to_string(variant.seed);
    int total = 0;
    json items = json::array();
    for (const SolvedExercise& item : variant.items) {
        total += item.points;
        const Expr answer = answer_expression(item.solution.answer, m_options);
        std::string text = print(answer, Syntax::Unicode, m_options);
        // In a Markdown table a | ends the cell, even in a code span.
        for (std::size_t bar = text.find('|'); bar != std::string::npos; bar = text.find('|', bar + 2)) {
            text.insert(bar, "\\");
        }
        items.push_back({{"number", static_cast<int>(items.size()) + 1},
                         {"id", item.exercise.id},
                         {"kind", std::string(kind_info(item.exercise.problem.kind).name)},
                         {"points", item.points},
                         {"points_word", points_word(item.points)},
                         {"answer_text", text},
                         {"answer", math(answer, m_format, m_options)}});
    }
    entry["total_points"] = total;
    entry["total_points_word"] = points_word(total);
    entry["items"] = std::move(items);
    m_variants.push_back(std::move(entry));
}

std::string ClassKey::render(const SheetHeader& header, const TemplateSet& templates) const {
    json data = header_data(header);
    data["variant_count"] = m_variants.size();
    data["variants"] = m_variants;
    return templates.render(template_name(m_format, "class-key"), data, escape_for(m_format));
}

std::string render_class_key(const SheetHeader& header, const std::vector<SheetVariant>& variants,
                             DocumentFormat format, const TemplateSet& templates, const PrintOptions& options) {
    ClassKey key(format, options);
    for (const SheetVariant& variant : variants) key.add(variant);
    return key.render(header, templates);
}

} // namespace qtutor
