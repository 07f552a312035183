#include "qtutor/render/solution/html_renderer.hpp"

#include <fmt/format.h>

#include "qtutor/render/print/answer_display.hpp"
#include "qtutor/render/text/html_text.hpp"

namespace qtutor {

namespace {

class HtmlRenderer {
public:
    HtmlRenderer(const PrintOptions& options, const PhraseSource& phrases) : m_options(options), m_phrases(phrases) {}

    std::string fragment(const Solution& solution) {
        m_out.clear();
        if (!solution.steps.empty()) {
            m_out += fmt::format("<details class=\"steps\" open>\n<summary>Worked steps ({})</summary>\n",
                                 solution.steps.size());
            list(solution.steps, 0);
            m_out += "</details>\n";
        }
        m_out += "<p class=\"answer\"><strong>Answer:</strong> " + html_math(answer_expression(solution.answer, m_options), m_options) +
                 "</p>\n";
        for (const auto& note : solution.notes) {
            m_out += "<div class=\"note\">\n<p><em>Note:</em> " + body(note) + "</p>\n";
            if (!note.substeps.empty()) list(note.substeps, 0);
            m_out += "</div>\n";
        }
        return m_out;
    }

private:
    // The phrase, then the formula on a line of its own (a block that scrolls
    // sideways on a narrow screen rather than running off it).
    std::string body(const Step& s) const {
        std::string out;
        const std::string phrase = step_phrase(m_phrases, s.phrase);
        if (!phrase.empty()) out += "<span class=\"phrase\">" + html_text(phrase) + "</span>";
        if (s.math) out += "<span class=\"formula\">" + html_math(s.math, m_options) + "</span>";
        return out;
    }

    void list(const std::vector<Step>& steps, std::size_t depth) {
        const std::string pad(2 * depth, ' ');
        m_out += pad + "<ol>\n";
        for (const auto& s : steps) {
            m_out += pad + "<li>" + body(s);
            if (!s.substeps.empty()) {
                m_out += "\n";
                list(s.substeps, depth + 1);
                m_out += pad;
            }
            m_out += "</li>\n";
        }
        m_out += pad + "</ol>\n";
    }

    const PrintOptions& m_options;
    const PhraseSource& m_phrases;
    std::string m_out;
};

} // namespace

std::string html_math_tex(std::string_view tex) { return "<span class=\"math\">" + html_text(tex) + "</span>"; }

std::string html_math(const Expr& e, const PrintOptions& options) { return html_math_tex(print(e, Syntax::Latex, options)); }

std::string render_html_fragment(const Solution& solution, const PrintOptions& options, const PhraseSource& phrases) {
    return HtmlRenderer(options, phrases).fragment(solution);
}

} // namespace qtutor
