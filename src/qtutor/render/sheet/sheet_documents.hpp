#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/generate/solved_exercises.hpp"
#include "qtutor/core/model/student.hpp"
#include "qtutor/render/print/expr_printer.hpp"
#include "qtutor/render/sheet/template_set.hpp"

namespace qtutor {

// What the teacher puts at the top of a sheet; all of it is escaped for the
// format it goes into. Empty fields are left out.
struct SheetHeader {
    std::string title;
    std::string school;
    std::string course;
    std::string date;
    bool pictures = true; // answer keys draw the rotation exercises (sheet_pictures.hpp)
    // An exam: worksheets print no section rules (the formulas) but the exam's
    // instructions, the phrase sheet.exam_instructions of content/phrases.json.
    bool exam = false;
    // How answers to every item are judged: the significant figures and the angle
    // tolerance the worksheets state and the keys carry (--significant-figures,
    // --angle-tolerance); whether −q counts is each kind's own (answer_key_policy).
    CheckPolicy rules{};
};

// One student's version of the sheet (or the only one, without a roster).
struct SheetVariant {
    std::optional<Student> student;
    std::uint64_t seed = 0;
    std::vector<SolvedExercise> items;
};

// The document formats a sheet is written in. Html pages carry KaTeX inline
// (style, fonts and script) and render their math offline.
enum class DocumentFormat { Markdown, Latex, Html };

// The worksheet of a variant (md/, tex/ or html/worksheet.mustache):
// header, name, student id and score lines, then the exercises grouped by
// section with the section's rule, numbered 1..n, each with its points and
// prompt. The HTML worksheet is also homework in the browser: an answer box per
// exercise (input[name=answer] in article[data-id]) kept in localStorage under the
// variant's storage key, "Read as" through the WebAssembly module when the program
// has it (practice_pages_available()), and Download my answers (the CSV of `qtutor
// grade`); it carries no answer, verdict or key. Same inputs give the same bytes.
// Throws qtutor::Error for a template problem or an unknown section slug,
// std::out_of_range for an unknown prompt.
std::string render_worksheet(const SheetHeader& header, const SheetVariant& variant, DocumentFormat format,
                             const TemplateSet& templates, const PrintOptions& options = {});

// The answer key of a variant (md/, tex/ or html/answer-key.mustache): as the
// worksheet, with every exercise's full worked solution (the steps of `qtutor
// solve`, the answer and the notes; foldable in HTML). Throws like render_worksheet.
std::string render_answer_key(const SheetHeader& header, const SheetVariant& variant, DocumentFormat format,
                              const TemplateSet& templates, const PrintOptions& options = {});

// The class key (md/ or tex/class-key.mustache): answers only, for marking
// paper sheets; a section per variant, one line per exercise with its number,
// id, points and final answer (Markdown: the Unicode text of answer-key.json's
// answer.text). Made a variant at a time: it keeps each variant's answers as the
// template's data (a few lines of text), not the variant, so a large roster costs
// little more than the file it writes.
class ClassKey {
public:
    // Throws std::invalid_argument for Html (there is no HTML class key).
    ClassKey(DocumentFormat format, const PrintOptions& options = {});
    void add(const SheetVariant& variant);
    // The whole document. Throws like render_worksheet.
    std::string render(const SheetHeader& header, const TemplateSet& templates) const;

private:
    DocumentFormat m_format;
    PrintOptions m_options;
    nlohmann::json m_variants = nlohmann::json::array();
};

// The class key of these variants at once (ClassKey, for a few variants).
std::string render_class_key(const SheetHeader& header, const std::vector<SheetVariant>& variants,
                             DocumentFormat format, const TemplateSet& templates, const PrintOptions& options = {});

// The practice page of a variant (html/practice.mustache): the worksheet's
// exercises, each an <article data-id="ITEM"> with an answer box, a live "Read as"
// preview, Check (the verdict, score and mistake of `qtutor check`), Hint (the steps
// of `qtutor solve` one at a time) and Show solution, worked in the page by the
// WebAssembly module, which the page carries inline with KaTeX and each item of
// the JSON key (the answers are in the page: it is for practice). Progress is kept
// in the browser's localStorage under the variant's storage key. Throws qtutor::Error
// when the program was built without the module (practice_pages_available()),
// and like render_worksheet.
std::string render_practice_page(const SheetHeader& header, const SheetVariant& variant, const TemplateSet& templates,
                                 const PrintOptions& options = {});

// Whether this program can write practice pages: it was built with the
// WebAssembly module (QTUTOR_WEB_MODULE).
bool practice_pages_available();

// The one line that refuses practice pages in a program built without the module.
extern const char* const practice_pages_unavailable;

// The name of the section group an item belongs to: the exercise's section
// slug, or the section of its kind when the exercise names none.
std::string item_section(const Exercise& exercise);

} // namespace qtutor
