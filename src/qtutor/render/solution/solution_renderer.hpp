#pragma once

// Every renderer of a worked solution, for callers that offer all formats:
// render_text, render_markdown, render_latex_fragment, render_latex_document
// and solution_json, each a pure function of the Solution, the PrintOptions
// and the phrase source.
#include "qtutor/render/solution/json_renderer.hpp"
#include "qtutor/render/solution/latex_renderer.hpp"
#include "qtutor/render/solution/markdown_renderer.hpp"
#include "qtutor/render/solution/text_renderer.hpp"
