#pragma once

#include <string>
#include <string_view>

#include "qtutor/core/model/exercise.hpp"
#include "qtutor/core/model/expr.hpp"
#include "qtutor/core/model/problem.hpp"
#include "qtutor/render/print/expr_printer.hpp"

namespace qtutor {

// Where a prompt goes: the terminal (Unicode math), Markdown or LaTeX (math in $…$),
// or HTML (words escaped, math as html_math elements for KaTeX).
enum class PromptSyntax { Unicode, Markdown, Latex, Html };

// The operand a prompt placeholder names ("q", "q1", "a", "real", "v", "axis",
// "angle"), as math in the forms the solvers write given data: components of
// quaternions as guessed_forms (1/√6), the angle in degrees. Throws
// std::logic_error for an unknown name or one the problem does not have.
Expr prompt_operand(const Problem& problem, std::string_view placeholder);

// The exercise's prompt wording (prompt_template(kind, exercise.prompt)) with
// every placeholder replaced by its operand as math, the words escaped for the
// syntax (markdown_inline_text, latex_text, html_text). Throws std::out_of_range when the
// kind has no wording with that index and std::logic_error like prompt_operand.
std::string render_prompt(const Exercise& exercise, PromptSyntax syntax, const PrintOptions& options = {});

} // namespace qtutor
