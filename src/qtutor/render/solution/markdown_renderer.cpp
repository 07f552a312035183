#include "qtutor/render/solution/markdown_renderer.hpp"

#include <fmt/format.h>

#include "qtutor/core/model/kind.hpp"
#include "qtutor/render/print/answer_display.hpp"
#include "qtutor/render/text/markdown_text.hpp"

namespace qtutor {

namespace {

class MarkdownRenderer {
public:
    MarkdownRenderer(const PrintOptions& options, const PhraseSource& phrases) : m_options(options), m_phrases(phrases) {}

    std::string render(const Solution& solution) {
        const KindInfo& info = kind_info(solution.problem.kind);
        m_out = fmt::format("## {} (section {})\n\n", markdown_text(solution_title(solution, m_phrases)), info.section);
        if (solution.given) m_out += "**Given:** " + math(solution.given) + "\n\n";
        body(solution);
        return m_out;
    }

    std::string fragment(const Solution& solution) {
        m_out.clear();
        body(solution);
        return m_out;
    }

private:
    // The steps, the answer and the notes.
    void body(const Solution& solution) {
        for (std::size_t i = 0; i < solution.steps.size(); ++i) step(solution.steps[i], fmt::format("{}.", i + 1), 0, true);
        if (!solution.steps.empty()) m_out += "\n";
        m_out += "**Answer:** " + math(answer_expression(solution.answer, m_options)) + "\n";
        for (const auto& note : solution.notes) {
            m_out += "\n";
            step(note, "**Note:**", 0, false);
        }
    }

    std::string math(const Expr& e) const { return markdown_formula(e, m_options); }

    // A list item (or a paragraph for a note): the phrase, a hard line break
    // (backslash), the math on the item's content column, then nested items
    // for the substeps.
    void step(const Step& s, const std::string& marker, std::size_t indent, bool list_item) {
        const std::string pad(indent, ' ');
        const std::size_t column = list_item ? indent + marker.size() + 1 : 0;
        const std::string text = markdown_text(step_phrase(m_phrases, s.phrase));
        m_out += pad + marker + " ";
        if (!text.empty() && s.math) {
            m_out += text + "\\\n" + std::string(column, ' ') + math(s.math) + "\n";
        } else {
            m_out += (s.math ? math(s.math) : text) + "\n";
        }
        for (std::size_t i = 0; i < s.substeps.size(); ++i) step(s.substeps[i], fmt::format("{}.", i + 1), column, true);
    }

    PrintOptions m_options;
    const PhraseSource& m_phrases;
    std::string m_out;
};

} // namespace

std::string markdown_formula(const Expr& e, const PrintOptions& options) {
    PrintOptions markdown = options;
    markdown.latex_breaks = false;
    return markdown_math(print(e, Syntax::Latex, markdown));
}

std::string render_markdown(const Solution& solution, const PrintOptions& options, const PhraseSource& phrases) {
    return MarkdownRenderer(options, phrases).render(solution);
}

std::string render_markdown_fragment(const Solution& solution, const PrintOptions& options, const PhraseSource& phrases) {
    return MarkdownRenderer(options, phrases).fragment(solution);
}

} // namespace qtutor
