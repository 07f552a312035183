#include "qtutor/render/solution/text_renderer.hpp"

#include <vector>

#include <fmt/format.h>

#include "qtutor/core/base/utf8.hpp"
#include "qtutor/core/model/kind.hpp"
#include "qtutor/render/print/answer_display.hpp"
#include "qtutor/render/text/text_width.hpp"

namespace qtutor {

namespace {

constexpr std::size_t page_width = 80;

class TextRenderer {
public:
    TextRenderer(const PrintOptions& options, const PhraseSource& phrases) : m_options(options), m_phrases(phrases) {}

    std::string render(const Solution& solution) {
        const KindInfo& info = kind_info(solution.problem.kind);
        m_out = fmt::format("{} (section {})\n", solution_title(solution, m_phrases), info.section);
        if (solution.given) m_out += "Given: " + print(solution.given, Syntax::Unicode, m_options) + "\n";
        if (!solution.steps.empty()) m_out += "\n";
        m_recording = true;
        for (std::size_t i = 0; i < solution.steps.size(); ++i) step(solution.steps[i], fmt::format("{}.", i + 1), 0);
        m_recording = false;
        const std::vector<std::string> answer = lines(answer_expression(solution.answer, m_options));
        if (answer.size() == 1) {
            m_out += "\nAnswer: " + answer[0] + "\n";
        } else {
            m_out += "\nAnswer:\n";
            for (const auto& line : answer) m_out += "   " + line + "\n";
        }
        if (!solution.notes.empty()) m_out += "\n";
        for (const auto& note : solution.notes) step(note, "Note:", 0);
        return m_out;
    }

    // The text of each step printed by render(), without its substeps.
    std::vector<std::string> take_step_blocks() { return std::move(m_blocks); }

private:
    // The math of a step: one line, or a block when matrices stand on several.
    std::vector<std::string> lines(const Expr& e) const {
        if (!e) return {};
        if (m_options.block_matrices) return print_block(e, Syntax::Unicode, m_options);
        return {print(e, Syntax::Unicode, m_options)};
    }

    // "label phrase" at indent, the math below it at the phrase's column, then the substeps.
    void step(const Step& s, const std::string& label, std::size_t indent) {
        const std::string prefix = std::string(indent, ' ') + label + " ";
        const std::size_t column = display_width(prefix);
        const std::string text = step_phrase(m_phrases, s.phrase);
        const std::vector<std::string> math = lines(s.math);
        const std::size_t start = m_out.size();
        if (text.empty() && math.size() == 1) {
            m_out += prefix + math[0] + "\n";
        } else {
            m_out += text.empty() ? std::string(indent, ' ') + label + "\n" : wrap_words(text, prefix, column, page_width);
            for (const auto& line : math) m_out += std::string(column, ' ') + line + "\n";
        }
        if (m_recording) m_blocks.push_back(m_out.substr(start));
        // 1. → 1.1, 1.2; 1.1 → 1.1.1; notes number their substeps 1, 2.
        const std::string stem = label.back() == '.' ? label.substr(0, label.size() - 1) : label == "Note:" ? "" : label;
        for (std::size_t i = 0; i < s.substeps.size(); ++i) {
            step(s.substeps[i], stem.empty() ? fmt::format("{}.", i + 1) : fmt::format("{}.{}", stem, i + 1), column);
        }
    }

    const PrintOptions& m_options;
    const PhraseSource& m_phrases;
    std::string m_out;
    std::vector<std::string> m_blocks; // the lines of each step without its substeps, in the order printed
    bool m_recording = false;          // while the steps (not the notes) are printed
};

} // namespace

std::string render_text(const Solution& solution, const PrintOptions& options, const PhraseSource& phrases) {
    return TextRenderer(options, phrases).render(solution);
}

std::vector<std::string> render_text_steps(const Solution& solution, const PrintOptions& options,
                                           const PhraseSource& phrases) {
    TextRenderer renderer(options, phrases);
    renderer.render(solution);
    return renderer.take_step_blocks();
}

} // namespace qtutor
