#include <cctype>
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/generate/exercise_generator.hpp"
#include "qtutor/core/base/random.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/render/solution/markdown_renderer.hpp"
#include "qtutor/render/solution/prompt_renderer.hpp"

using namespace qtutor;

namespace {

Exercise exercise_of(Problem problem, int prompt) {
    const std::string slug = section_of(problem.kind).slug;
    return Exercise{slug + "-1", slug, std::move(problem), prompt};
}

Problem norm_problem() {
    Problem p;
    p.kind = Kind::Norm;
    p.quaternions = {Quaternion{Number(1), Number(0), Number(2), Number(-3)}};
    return p;
}

// '$' signs that are not \$.
std::size_t math_delimiters(const std::string& latex) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < latex.size(); ++i) {
        if (latex[i] == '$' && (i == 0 || latex[i - 1] != '\\')) ++count;
    }
    return count;
}

// Every kind, every wording, every difficulty: a drawn problem of the wording's operand form.
struct PromptCase {
    Exercise exercise;
    Difficulty difficulty;
};

std::vector<PromptCase> all_prompt_cases() {
    const GeneratorSpec& spec = generator_spec();
    std::vector<PromptCase> cases;
    SplitMix64 rng(20240501);
    for (const auto& section : spec.sections) {
        for (const auto& kind : section.kinds) {
            for (int p = 0; p < kind.prompt_count(); ++p) {
                for (const Difficulty d : all_difficulties) {
                    Problem problem = draw_problem(kind.kind, d, spec, rng, kind.prompt_forms[static_cast<std::size_t>(p)]);
                    // A story's wordings too (word problems), told as its story.
                    cases.push_back({Exercise{section.slug + "-1", section.slug, std::move(problem), p, kind.story}, d});
                }
            }
        }
    }
    return cases;
}

} // namespace

TEST(PromptRenderer, NormPromptInEachSyntax) {
    const Exercise e = exercise_of(norm_problem(), 0);
    EXPECT_EQ(render_prompt(e, PromptSyntax::Unicode), "Calculate the norm N(q) of the quaternion q = [1, 0, 2, \u22123].");
    // "q = [value]" is one formula where formulas are typeset, never broken after "=" in LaTeX.
    EXPECT_EQ(render_prompt(e, PromptSyntax::Markdown), "Calculate the norm N(q) of the quaternion $q = [1, 0, 2, -3]$.");
    EXPECT_EQ(render_prompt(e, PromptSyntax::Latex), "Calculate the norm N(q) of the quaternion $q = \\nobreak [1, 0, 2, -3]$.");
}

TEST(PromptRenderer, AnglesCarryTheDegreeSign) {
    Problem p;
    p.kind = Kind::Rotation;
    p.axis = Vec3{Number(1), Number(2), Number(2)};
    p.angle = Angle::from_degrees(Number(90));
    const Exercise e = exercise_of(p, 0);
    EXPECT_EQ(render_prompt(e, PromptSyntax::Unicode),
              "Write the quaternion of a rotation of 90\u00B0 about the vector v = (1, 2, 2).");
    EXPECT_EQ(render_prompt(e, PromptSyntax::Latex),
              "Write the quaternion of a rotation of $90^{\\circ}$ about the vector $\\vec{v} = \\nobreak (1, 2, 2)$.");
}

TEST(PromptRenderer, GivenQuaternionsUseTheChaptersForms) {
    // [1/√6, 0, 2/√6, 1/√6] as the chapter writes a normalized quaternion, and √2/2 for cos 45°.
    Problem p;
    p.kind = Kind::Matrix;
    p.quaternions = {Quaternion{Exact::sqrt_of(6, Rational(1, 6)), Number(0), Exact::sqrt_of(6, Rational(1, 3)),
                                Exact::sqrt_of(2, Rational(1, 2))}};
    const Exercise e = exercise_of(p, 0);
    EXPECT_EQ(render_prompt(e, PromptSyntax::Unicode),
              "Write the rotation matrix of the quaternion q = [1/\u221A6, 0, 2/\u221A6, \u221A2/2].");
    EXPECT_EQ(render_prompt(e, PromptSyntax::Latex),
              "Write the rotation matrix of the quaternion $q = \\nobreak [\\frac{1}{\\sqrt{6}}, 0, \\frac{2}{\\sqrt{6}}, "
              "\\frac{\\sqrt{2}}{2}]$.");
}

TEST(PromptRenderer, CombineNamesEveryOperand) {
    Problem p;
    p.kind = Kind::Combine;
    p.scalars = {Number(3), Number(-2)};
    p.quaternions = {Quaternion{Number(2), Number(1), Number(0), Number(-1)}, Quaternion{Number(3), Number(1), Number(-2), Number(1)}};
    EXPECT_EQ(render_prompt(exercise_of(p, 0), PromptSyntax::Unicode),
              "Calculate the linear combination a q1 + b q2 with a = 3, b = \u22122, q1 = [2, 1, 0, \u22121] and "
              "q2 = [3, 1, \u22122, 1].");
}

TEST(PromptRenderer, RotateHasTwoOperandForms) {
    Problem by_axis;
    by_axis.kind = Kind::Rotate;
    by_axis.axis = Vec3{Number(1), Number(0), Number(0)};
    by_axis.angle = Angle::from_degrees(Number(90));
    by_axis.vector = Vec3{Number(0), Number(1), Number(2)};
    EXPECT_EQ(render_prompt(exercise_of(by_axis, 4), PromptSyntax::Unicode),
              "Rotate the vector v = (0, 1, 2) by 90\u00B0 about the axis (1, 0, 0), using a quaternion.");
    // A wording that names {q} cannot be filled from an axis and an angle.
    EXPECT_THROW(render_prompt(exercise_of(by_axis, 0), PromptSyntax::Unicode), std::logic_error);
}

TEST(PromptRenderer, WordsKeepTheirPunctuation) {
    // Rodrigues' apostrophe is text in every syntax, outside the math.
    Problem p;
    p.kind = Kind::Rodrigues;
    p.axis = Vec3{Number(0), Number(0), Number(1)};
    p.angle = Angle::from_degrees(Number(60));
    const Exercise e = exercise_of(p, 0);
    EXPECT_EQ(render_prompt(e, PromptSyntax::Markdown),
              "Use Rodrigues' formula to write the matrix of a rotation of $60^{\\circ}$ about the vector $(0, 0, 1)$.");
    EXPECT_EQ(render_prompt(e, PromptSyntax::Latex),
              "Use Rodrigues' formula to write the matrix of a rotation of $60^{\\circ}$ about the vector $(0, 0, 1)$.");
}

TEST(PromptRenderer, UnknownWordingIndexIsOutOfRange) {
    EXPECT_THROW(render_prompt(exercise_of(norm_problem(), 99), PromptSyntax::Unicode), std::out_of_range);
}

TEST(PromptRenderer, EveryKindsEveryPromptRendersInAllSyntaxes) {
    const auto cases = all_prompt_cases();
    ASSERT_GT(cases.size(), 150U); // 18 kinds, 3 wordings (rotate 6), 3 difficulties
    PrintOptions markdown_options;
    markdown_options.latex_breaks = false;
    for (const auto& [exercise, difficulty] : cases) {
        const Kind kind = exercise.problem.kind;
        const std::string wording(prompt_template(exercise));
        SCOPED_TRACE(std::string(kind_info(kind).name) + " prompt " + std::to_string(exercise.prompt) + " " +
                     std::string(difficulty_name(difficulty)));
        const std::string text = render_prompt(exercise, PromptSyntax::Unicode);
        const std::string md = render_prompt(exercise, PromptSyntax::Markdown);
        const std::string latex = render_prompt(exercise, PromptSyntax::Latex);

        // No placeholder is left: the Unicode text has no brace at all, the
        // others no {name} of a placeholder.
        EXPECT_EQ(text.find('{'), std::string::npos) << text;
        // (\vec{v} is LaTeX, not the placeholder {v}: a tag right after a command's letters is.)
        const auto has_tag = [](const std::string& s, const std::string& tag) {
            for (std::size_t at = s.find(tag); at != std::string::npos; at = s.find(tag, at + 1)) {
                if (at == 0 || std::isalpha(static_cast<unsigned char>(s[at - 1])) == 0) return true;
            }
            return false;
        };
        for (const auto name : placeholder_names()) {
            const std::string tag = "{" + std::string(name) + "}";
            EXPECT_FALSE(has_tag(md, tag)) << md;
            EXPECT_FALSE(has_tag(latex, tag)) << latex;
        }
        // Each operand appears as the printers write it, at the end of its formula (which
        // begins with the operand's name where the wording has "q1 = {q1}").
        for (const auto name : prompt_placeholders(wording)) {
            const Expr operand = prompt_operand(exercise.problem, name);
            EXPECT_NE(text.find(print(operand, Syntax::Unicode)), std::string::npos) << name << " in " << text;
            // A matrix is written in Markdown as markdown_formula sets it (rows by \cr, wider rows).
            const std::string md_operand = name == "matrix" ? markdown_formula(operand, markdown_options)
                                                            : print(operand, Syntax::Latex, markdown_options) + "$";
            EXPECT_NE(md.find(md_operand), std::string::npos) << name << " in " << md;
            EXPECT_NE(latex.find(print(operand, Syntax::Latex) + "$"), std::string::npos) << name << " in " << latex;
            const std::string named = wording.find(std::string(name) + " = {" + std::string(name) + "}") != std::string::npos
                                          ? std::string(name)
                                          : "";
            if (!named.empty() && name != "real") {
                EXPECT_EQ(latex.find(" " + named + " = $"), std::string::npos) << name << " outside its formula in " << latex;
            }
        }
        // The words around the operands are the wording's own.
        const std::string first_words = wording.substr(0, wording.find('{'));
        EXPECT_TRUE(text.starts_with(first_words)) << text;
        // Math opens and closes: one pair of $ per placeholder.
        const std::size_t placeholders = prompt_placeholders(wording).size();
        EXPECT_EQ(math_delimiters(latex), 2 * placeholders) << latex;
        EXPECT_EQ(math_delimiters(latex) % 2, 0U) << latex;
        EXPECT_EQ(math_delimiters(md), 2 * placeholders) << md;
        // Markdown math has no \allowbreak (MathJax 3 lacks it).
        EXPECT_EQ(md.find("allowbreak"), std::string::npos) << md;
    }
}
