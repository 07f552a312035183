#pragma once

// Every renderer of a worked solution, for callers that offer all formats:
// render_text, render_markdown, render_latex_fragment, render_latex_document
// and solution_json, each a pure function of the Solution, the PrintOptions
// and the phrase source.
#include "qtutor/render/json_renderer.hpp"
#include "qtutor/render/latex_renderer.hpp"
#include "qtutor/render/markdown_renderer.hpp"
#include "qtutor/render/text_renderer.hpp"
