#include "qtutor/render/solution/latex_renderer.hpp"

#include <fmt/format.h>

#include "qtutor/core/model/kind.hpp"
#include "qtutor/render/print/answer_display.hpp"
#include "qtutor/render/text/latex_text.hpp"

namespace qtutor {

namespace {

class LatexRenderer {
public:
    LatexRenderer(const PrintOptions& options, const PhraseSource& phrases) : m_options(options), m_phrases(phrases) {}

    std::string fragment(const Solution& solution) {
        m_out.clear();
        if (!solution.steps.empty()) enumerate(solution.steps, 0);
        m_out += "\\noindent\\textbf{Answer:} " + math(answer_expression(solution.answer, m_options)) + "\n";
        for (const auto& note : solution.notes) {
            m_out += "\n\\noindent\\textit{Note:} " + item_body(note, "") + "\n";
            if (!note.substeps.empty()) enumerate(note.substeps, 0);
        }
        return m_out;
    }

    std::string document(const Solution& solution) {
        const KindInfo& info = kind_info(solution.problem.kind);
        std::string out = "\\documentclass{article}\n\\usepackage{amsmath}\n\\usepackage{amssymb}\n\\begin{document}\n\n";
        out += fmt::format("\\section*{{{} (section {})}}\n\n", latex_text(solution_title(solution, m_phrases)),
                           latex_text(info.section));
        if (solution.given) out += "\\noindent\\textbf{Given:} " + math(solution.given) + "\n\n";
        out += fragment(solution);
        out += "\n\\end{document}\n";
        return out;
    }

private:
    std::string math(const Expr& e) const { return "\\(" + print(e, Syntax::Latex, m_options) + "\\)"; }

    // "phrase\\ \(math\)", or whichever of the two the step has; the math line starts with pad.
    std::string item_body(const Step& s, const std::string& pad) const {
        const std::string text = latex_text(step_phrase(m_phrases, s.phrase));
        if (!s.math) return text;
        return text.empty() ? math(s.math) : text + "\\\\\n" + pad + math(s.math);
    }

    void enumerate(const std::vector<Step>& steps, std::size_t depth) {
        const std::string pad(2 * depth, ' ');
        m_out += pad + "\\begin{enumerate}\n";
        for (const auto& s : steps) {
            m_out += pad + "\\item " + item_body(s, pad + "  ") + "\n";
            if (!s.substeps.empty()) enumerate(s.substeps, depth + 1);
        }
        m_out += pad + "\\end{enumerate}\n";
    }

    const PrintOptions& m_options;
    const PhraseSource& m_phrases;
    std::string m_out;
};

} // namespace

std::string render_latex_fragment(const Solution& solution, const PrintOptions& options, const PhraseSource& phrases) {
    return LatexRenderer(options, phrases).fragment(solution);
}

std::string render_latex_document(const Solution& solution, const PrintOptions& options, const PhraseSource& phrases) {
    return LatexRenderer(options, phrases).document(solution);
}

} // namespace qtutor
