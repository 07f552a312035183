#include "qtutor/render/solution/prompt_renderer.hpp"

#include <optional>
#include <stdexcept>

#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/literals.hpp"
#include "qtutor/core/solve/names.hpp"
#include "qtutor/core/solve/units.hpp"
#include "qtutor/catalog/content_catalog.hpp"
#include "qtutor/render/solution/html_renderer.hpp"
#include "qtutor/render/solution/markdown_renderer.hpp"
#include "qtutor/render/text/html_text.hpp"
#include "qtutor/render/text/latex_text.hpp"
#include "qtutor/render/text/markdown_text.hpp"

namespace qtutor {

namespace {

[[noreturn]] void missing(std::string_view placeholder) {
    throw std::logic_error("prompt placeholder {" + std::string(placeholder) + "}: the problem has no such operand");
}

const Quaternion& quaternion_at(const Problem& problem, std::size_t i, std::string_view placeholder) {
    if (i >= problem.quaternions.size()) missing(placeholder);
    return problem.quaternions[i];
}

const Number& scalar_at(const Problem& problem, std::size_t i, std::string_view placeholder) {
    if (i >= problem.scalars.size()) missing(placeholder);
    return problem.scalars[i];
}

Expr given_quaternion(const Quaternion& q) {
    return solvers::quaternion_literal(q, solvers::guessed_forms(solvers::values_of(q)));
}

std::string math(const Expr& e, PromptSyntax syntax, const PrintOptions& options) {
    switch (syntax) {
    case PromptSyntax::Unicode: return print(e, Syntax::Unicode, options);
    case PromptSyntax::Markdown: return markdown_formula(e, options);
    case PromptSyntax::Latex: return "$" + print(e, Syntax::Latex, options) + "$";
    case PromptSyntax::Html: return html_math(e, options);
    }
    throw std::logic_error("unknown prompt syntax");
}

std::string words(std::string_view text, PromptSyntax syntax) {
    switch (syntax) {
    case PromptSyntax::Unicode: return std::string(text);
    case PromptSyntax::Markdown: return markdown_text(text);
    case PromptSyntax::Latex: return latex_text(text);
    case PromptSyntax::Html: return html_text(text);
    }
    throw std::logic_error("unknown prompt syntax");
}

// The chapter's symbol for a name a prompt writes before "= {placeholder}" (q1 → q₁,
// v → v⃗), or nothing for words that are no such name.
std::optional<Expr> symbol_named(std::string_view name) {
    namespace names = solvers::names;
    if (name == "q") return names::q();
    if (name == "q1") return names::q("1");
    if (name == "q2") return names::q("2");
    if (name == "v") return names::arrow("v");
    if (name == "a" || name == "b") return names::scalar(std::string(name));
    return std::nullopt;
}

// "... q1 = " before a placeholder: the words without "q1 = ", and the symbol q₁. In the
// typeset syntaxes "q₁ = [value]" is then one formula, set in math as a whole and, in
// LaTeX, never broken after its "=".
std::optional<Expr> take_name(std::string_view& words) {
    constexpr std::string_view equals = " = ";
    if (!words.ends_with(equals)) return std::nullopt;
    const std::string_view before = words.substr(0, words.size() - equals.size());
    const std::size_t space = before.find_last_of(" (");
    const std::string_view name = space == std::string_view::npos ? before : before.substr(space + 1);
    std::optional<Expr> symbol = symbol_named(name);
    if (symbol) words = words.substr(0, words.size() - equals.size() - name.size());
    return symbol;
}

std::string named_math(const Expr& name, const Expr& value, PromptSyntax syntax, const PrintOptions& options) {
    switch (syntax) {
    case PromptSyntax::Latex:
        return "$" + print(name, Syntax::Latex, options) + " = \\nobreak " + print(value, Syntax::Latex, options) + "$";
    case PromptSyntax::Html: {
        PrintOptions unbroken = options; // no \allowbreak after the "="
        unbroken.latex_breaks = false;
        return math(ex::equals({name, value}), syntax, unbroken);
    }
    case PromptSyntax::Unicode:
    case PromptSyntax::Markdown: return math(ex::equals({name, value}), syntax, options);
    }
    throw std::logic_error("unknown prompt syntax");
}

} // namespace

Expr prompt_operand(const Problem& problem, std::string_view placeholder) {
    // Combine reads A Q1 B Q2: scalars {a, b}; from-parts has scalars {real}.
    if (placeholder == "q") return given_quaternion(quaternion_at(problem, 0, placeholder));
    if (placeholder == "q1") return given_quaternion(quaternion_at(problem, 0, placeholder));
    if (placeholder == "q2") return given_quaternion(quaternion_at(problem, 1, placeholder));
    if (placeholder == "a" || placeholder == "real") return ex::num(scalar_at(problem, 0, placeholder));
    if (placeholder == "b") return ex::num(scalar_at(problem, 1, placeholder));
    const auto vector_in = [&](const std::optional<Vec3>& v) {
        if (!v) missing(placeholder);
        return solvers::vector_literal(*v);
    };
    const auto angle_in = [&](const std::optional<Angle>& a) {
        if (!a) missing(placeholder);
        return solvers::degrees_of(*a);
    };
    if (placeholder == "v") return vector_in(problem.vector);
    if (placeholder == "axis" || placeholder == "axis1") return vector_in(problem.axis);
    if (placeholder == "angle" || placeholder == "angle1") return angle_in(problem.angle);
    if (placeholder == "axis2") return vector_in(problem.axis2);
    if (placeholder == "angle2") return angle_in(problem.angle2);
    if (placeholder == "matrix") {
        if (!problem.matrix) missing(placeholder);
        return solvers::matrix_literal(*problem.matrix);
    }
    if (placeholder == "units") {
        if (problem.units.empty()) missing(placeholder);
        return solvers::units_expression(problem.units);
    }
    throw std::logic_error("unknown prompt placeholder {" + std::string(placeholder) + "}");
}

std::string render_prompt(const Exercise& exercise, PromptSyntax syntax, const PrintOptions& options) {
    const std::string_view wording = prompt_template(exercise);
    std::string out;
    std::size_t pos = 0;
    // content_catalog has checked that braces pair up and name known placeholders.
    while (pos < wording.size()) {
        const std::size_t open = wording.find('{', pos);
        std::string_view text = wording.substr(pos, open == std::string_view::npos ? std::string_view::npos : open - pos);
        // The terminal's text keeps the words as written (q1 = [..]): it has no formulas.
        const std::optional<Expr> name =
            open != std::string_view::npos && syntax != PromptSyntax::Unicode ? take_name(text) : std::nullopt;
        out += words(text, syntax);
        if (open == std::string_view::npos) break;
        const std::size_t close = wording.find('}', open);
        if (close == std::string_view::npos) throw std::logic_error("prompt: '{' without '}' in \"" + std::string(wording) + "\"");
        const Expr operand = prompt_operand(exercise.problem, wording.substr(open + 1, close - open - 1));
        out += name ? named_math(*name, operand, syntax, options) : math(operand, syntax, options);
        pos = close + 1;
    }
    return out;
}

} // namespace qtutor
