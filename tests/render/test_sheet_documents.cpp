#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "qtutor/catalog/phrase_catalog.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/render/print/answer_display.hpp"
#include "qtutor/render/solution/latex_renderer.hpp"
#include "qtutor/render/solution/markdown_renderer.hpp"
#include "qtutor/render/solution/prompt_renderer.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"
#include "qtutor/render/sheet/template_set.hpp"
#include "qtutor/render/text/markdown_text.hpp"
#include "render/sheet_fixtures.hpp"
#include "support/latex_compile.hpp"
#include "support/required_tool.hpp"

using namespace qtutor;
using qtutor::testing::hostile_name;
using qtutor::testing::count_of;
using qtutor::testing::make_variant;
using qtutor::testing::sample_header;

namespace fs = std::filesystem;

namespace {

// A fresh folder of template files for one test.
fs::path template_folder(const std::string& name, const std::vector<std::pair<std::string, std::string>>& files) {
    const fs::path folder = qtutor::testing::scratch_folder("templates-" + name);
    for (const auto& [file, text] : files) {
        fs::create_directories((folder / file).parent_path());
        std::ofstream(folder / file, std::ios::binary) << text;
    }
    return folder;
}

SheetHeader hostile_header() {
    SheetHeader header = sample_header();
    header.title = hostile_name;
    header.school = hostile_name;
    return header;
}

SheetVariant hostile_variant() {
    return make_variant(Difficulty::Easy, 7, 1, Student{"#1_~x", hostile_name}, {"norm", "rotation", "matrix"});
}

std::optional<fs::path> pdflatex() { return qtutor::testing::find_on_path("pdflatex"); }

// The LaTeX source without its math ($…$ and \(…\)), which is where a user's text lands.
std::string without_math(const std::string& latex) {
    std::string out;
    bool dollar = false;
    bool paren = false;
    for (std::size_t i = 0; i < latex.size(); ++i) {
        const bool escaped = i > 0 && latex[i - 1] == '\\';
        if (latex[i] == '$' && !escaped && !paren) {
            dollar = !dollar;
            continue;
        }
        if (latex[i] == '\\' && i + 1 < latex.size() && (latex[i + 1] == '(' || latex[i + 1] == ')') && !dollar) {
            paren = latex[i + 1] == '(';
            ++i;
            continue;
        }
        if (!dollar && !paren) out += latex[i];
    }
    return out;
}

} // namespace

TEST(SheetDocuments, SameInputsGiveIdenticalBytes) {
    const TemplateSet templates = TemplateSet::built_in();
    const SheetHeader header = sample_header();
    for (const DocumentFormat format : {DocumentFormat::Markdown, DocumentFormat::Latex}) {
        // Two variants generated and solved independently from the same seed.
        const SheetVariant a = make_variant(Difficulty::Medium, 42, 2, Student{"s1", "Ada"});
        const SheetVariant b = make_variant(Difficulty::Medium, 42, 2, Student{"s1", "Ada"});
        EXPECT_EQ(render_worksheet(header, a, format, templates), render_worksheet(header, b, format, templates));
        EXPECT_EQ(render_answer_key(header, a, format, templates), render_answer_key(header, b, format, templates));
        const SheetVariant other = make_variant(Difficulty::Medium, 43, 2, Student{"s1", "Ada"});
        EXPECT_NE(render_answer_key(header, a, format, templates), render_answer_key(header, other, format, templates));
    }
    const std::vector<SheetVariant> variants{make_variant(Difficulty::Easy, 1, 1, Student{"a", "A"}),
                                             make_variant(Difficulty::Easy, 2, 1, Student{"b", "B"})};
    for (const DocumentFormat format : {DocumentFormat::Markdown, DocumentFormat::Latex}) {
        EXPECT_EQ(render_class_key(header, variants, format, templates), render_class_key(header, variants, format, templates));
    }
}

TEST(SheetDocuments, MarkdownWorksheetHasHeaderLinesAndNumberedExercises) {
    const TemplateSet templates = TemplateSet::built_in();
    const SheetVariant variant = make_variant(Difficulty::Easy, 5, 2, Student{"s-17", "Ada Lovelace"});
    const std::size_t n = variant.items.size();
    ASSERT_EQ(n, 28U); // 14 sections, 2 each
    const std::string md = render_worksheet(sample_header(), variant, DocumentFormat::Markdown, templates);

    EXPECT_TRUE(md.starts_with("# Quaternions: homework 3\n\nSpringfield High \u2014 Math 101 \u2014 2024-05-01\n\n")) << md.substr(0, 200);
    // Each kind's points from content/sections.json; the score line adds them up (2 of each kind, 14 sections).
    EXPECT_NE(md.find("Name: Ada Lovelace\\\nStudent ID: s-17\\\nScore: \\_\\_\\_\\_\\_\\_ / 158\n"), std::string::npos);
    for (std::size_t i = 1; i <= n; ++i) {
        const Kind kind = variant.items[i - 1].exercise.problem.kind;
        const int points = generator_spec().kind_points(kind);
        EXPECT_EQ(count_of(md, "**Exercise " + std::to_string(i) + "** (" + std::to_string(points) + " points). "), 1U) << i;
    }
    EXPECT_EQ(count_of(md, "**Exercise "), n);
    // Grouped by section, with the chapter's number, title and rule.
    EXPECT_NE(md.find("\n## 5.c Multiplication of two quaternions\n\n$q_1 q_2 = "), std::string::npos);
    EXPECT_EQ(count_of(md, "\n## "), 14U);
    // Every prompt, as the prompt renderer writes it, and no worked answers.
    for (const auto& item : variant.items) {
        EXPECT_NE(md.find(render_prompt(item.exercise, PromptSyntax::Markdown)), std::string::npos) << item.exercise.id;
    }
    EXPECT_EQ(md.find("**Answer:**"), std::string::npos);
}

TEST(SheetDocuments, WorksheetWithoutStudentHasBlankLines) {
    const TemplateSet templates = TemplateSet::built_in();
    SheetHeader header = sample_header();
    header.school.clear();
    header.course.clear();
    header.date.clear();
    SheetVariant variant = make_variant(Difficulty::Easy, 5, 1, std::nullopt, {"norm"});
    variant.items.at(0).points = 1;
    const std::string md = render_worksheet(header, variant, DocumentFormat::Markdown, templates);
    EXPECT_TRUE(md.starts_with("# Quaternions: homework 3\n\nName: \\_\\_")) << md;
    EXPECT_NE(md.find("Score: \\_\\_\\_\\_\\_\\_ / 1\n"), std::string::npos) << md;
    EXPECT_NE(md.find("(1 point). "), std::string::npos) << md;
    const std::string tex = render_worksheet(header, variant, DocumentFormat::Latex, templates);
    EXPECT_NE(tex.find("Name: \\rule{8cm}{0.4pt}\\par\nStudent ID: \\rule{4cm}{0.4pt}\\par\nScore: \\rule{2cm}{0.4pt}\\,/\\,1\\par"),
              std::string::npos)
        << tex;
}

TEST(SheetDocuments, AnswerKeysHoldEveryWorkedSolution) {
    const TemplateSet templates = TemplateSet::built_in();
    const SheetVariant variant = make_variant(Difficulty::Hard, 9, 1, Student{"s-2", "Grace"});
    const std::string md = render_answer_key(sample_header(), variant, DocumentFormat::Markdown, templates);
    const std::string tex = render_answer_key(sample_header(), variant, DocumentFormat::Latex, templates);
    EXPECT_NE(md.find("# Quaternions: homework 3 \u2014 answer key\n"), std::string::npos);
    EXPECT_NE(md.find("Student: Grace (s-2)\\\nTotal: 80 points. Variant seed: 9.\n"), std::string::npos) << md.substr(0, 300);
    for (const auto& item : variant.items) {
        SCOPED_TRACE(item.exercise.id);
        // The steps of `qtutor solve`, without the title that the prompt replaces.
        const std::string md_steps = render_markdown_fragment(item.solution);
        EXPECT_NE(md.find(md_steps), std::string::npos);
        EXPECT_EQ(md_steps.find("## "), std::string::npos);
        EXPECT_NE(md_steps.find("**Answer:** $"), std::string::npos);
        EXPECT_NE(tex.find(render_latex_fragment(item.solution)), std::string::npos);
        EXPECT_NE(tex.find(render_prompt(item.exercise, PromptSyntax::Latex)), std::string::npos);
    }
    EXPECT_EQ(count_of(md, "**Answer:**"), variant.items.size());
    EXPECT_EQ(count_of(tex, "\\textbf{Answer:}"), variant.items.size());
    EXPECT_EQ(count_of(tex, "\\begin{enumerate}"), count_of(tex, "\\end{enumerate}"));
    EXPECT_TRUE(tex.starts_with("\\documentclass[11pt,a4paper]{article}\n")) << tex.substr(0, 200);
    EXPECT_NE(tex.find("{\\Large\\bfseries Quaternions: homework 3 --- answer key\\par}"), std::string::npos);
}

TEST(SheetDocuments, HostileTextIsEscapedForLatex) {
    const TemplateSet templates = TemplateSet::built_in();
    const SheetVariant variant = hostile_variant();
    for (const std::string& tex : {render_worksheet(hostile_header(), variant, DocumentFormat::Latex, templates),
                                   render_answer_key(hostile_header(), variant, DocumentFormat::Latex, templates),
                                   render_class_key(hostile_header(), {variant, variant}, DocumentFormat::Latex, templates)}) {
        EXPECT_EQ(tex.find("\\input"), std::string::npos);
        const std::string escaped = "O\\textquotesingle{}Brien \\& Co. \\textbackslash{}input\\{x\\} \\$50 \\#1 50\\% "
                                    "\\textasciitilde{}\\_\\textasciicircum{}\\{\\}";
        EXPECT_GE(count_of(tex, escaped), 3U); // title, school line, student name
        EXPECT_NE(tex.find("\\#1\\_\\textasciitilde{}x"), std::string::npos); // the student id
        // Outside math, no special of the name is left bare: & # % ~ _ ^ $ { }.
        const std::string text = without_math(tex);
        EXPECT_EQ(text.find(" & "), std::string::npos);
        for (const std::string raw : {"Brien & Co.", "{x}", "50 #1", "50% ", "~_^{}", "^{}"}) {
            EXPECT_EQ(text.find(raw), std::string::npos) << raw;
        }
        EXPECT_EQ(count_of(tex, "$50"), count_of(tex, "\\$50"));
    }
}

TEST(SheetDocuments, HostileTextIsEscapedForMarkdown) {
    const TemplateSet templates = TemplateSet::built_in();
    const SheetVariant variant = hostile_variant();
    const std::string md = render_worksheet(hostile_header(), variant, DocumentFormat::Markdown, templates);
    // ' and ^ too: pandoc would make a curly quote and a superscript of them.
    const std::string escaped = "O\\'Brien \\& Co. \\\\input{x} \\$50 \\#1 50% \\~\\_\\^{}";
    EXPECT_TRUE(md.starts_with("# " + escaped + "\n\n" + escaped + " \u2014 Math 101")) << md.substr(0, 300);
    EXPECT_NE(md.find("Name: " + escaped + "\\\nStudent ID: \\#1\\_\\~x\\\n"), std::string::npos) << md.substr(0, 400);
    EXPECT_EQ(md.find(hostile_name), std::string::npos);
    const std::string key = render_answer_key(hostile_header(), variant, DocumentFormat::Markdown, templates);
    EXPECT_NE(key.find("Student: " + escaped + " (\\#1\\_\\~x)"), std::string::npos);
    // A leading list marker or heading sign in a title stays text.
    SheetHeader header = sample_header();
    header.title = "1. -x #";
    EXPECT_TRUE(render_worksheet(header, variant, DocumentFormat::Markdown, templates).starts_with("# 1\\. -x \\#\n"));
    header.title = "- item";
    EXPECT_TRUE(render_worksheet(header, variant, DocumentFormat::Markdown, templates).starts_with("# \\- item\n"));
}

TEST(SheetDocuments, ControlCharactersAndBrokenUtf8DoNotReachTheOutput) {
    const TemplateSet templates = TemplateSet::built_in();
    SheetHeader header = sample_header();
    header.title = "Line one\n\nline two\t\xff end";
    const SheetVariant variant = make_variant(Difficulty::Easy, 1, 1, std::nullopt, {"norm"});
    const std::string tex = render_worksheet(header, variant, DocumentFormat::Latex, templates);
    EXPECT_NE(tex.find("{\\Large\\bfseries Line one  line two ? end\\par}"), std::string::npos);
    const std::string md = render_worksheet(header, variant, DocumentFormat::Markdown, templates);
    EXPECT_TRUE(md.starts_with("# Line one  line two \uFFFD end\n")) << md.substr(0, 80);
}

TEST(SheetDocuments, HostileLatexCompilesAndPrintsTheNameAsWritten) {
    const auto program = pdflatex();
    QTUTOR_REQUIRE_TOOL(program.has_value(), "pdflatex");
    const TemplateSet templates = TemplateSet::built_in();
    const SheetVariant variant = hostile_variant();
    for (const auto& [stem, tex] : std::vector<std::pair<std::string, std::string>>{
             {"hostile-worksheet", render_worksheet(hostile_header(), variant, DocumentFormat::Latex, templates)},
             {"hostile-answer-key", render_answer_key(hostile_header(), variant, DocumentFormat::Latex, templates)},
             {"hostile-class-key", render_class_key(hostile_header(), {variant, variant}, DocumentFormat::Latex, templates)}}) {
        SCOPED_TRACE(stem);
        const auto run = qtutor::testing::compile_latex(*program, tex, stem);
        ASSERT_EQ(run.status, 0) << run.log.substr(run.log.size() > 3000 ? run.log.size() - 3000 : 0);
        EXPECT_EQ(run.log.find("\n! "), std::string::npos);
        EXPECT_TRUE(fs::exists(run.pdf));
        const auto text = qtutor::testing::pdf_text(run.pdf);
        QTUTOR_REQUIRE_TOOL(text.has_value(), "pdftotext");
        EXPECT_GE(count_of(*text, hostile_name), 2U) << *text;
        EXPECT_NE(text->find("#1_~x"), std::string::npos);
    }
}

TEST(SheetDocuments, ClassKeyHasEveryStudentAndAnAnswerLinePerExercise) {
    const TemplateSet templates = TemplateSet::built_in();
    const std::vector<Student> students{{"s1", "Ada"}, {"s2", "Grace"}, {"s3", "Emmy"}};
    std::vector<SheetVariant> variants;
    for (std::size_t i = 0; i < students.size(); ++i) {
        variants.push_back(make_variant(Difficulty::Medium, 100 + i, 1, students[i], {"norm", "product", "matrix"}));
    }
    const std::string md = render_class_key(sample_header(), variants, DocumentFormat::Markdown, templates);
    const std::string tex = render_class_key(sample_header(), variants, DocumentFormat::Latex, templates);
    EXPECT_EQ(count_of(tex, "\\begin{document}"), 1U);
    std::size_t md_at = 0;
    std::size_t tex_at = 0;
    for (std::size_t i = 0; i < students.size(); ++i) {
        // The students in roster order, each under a heading of their own.
        md_at = md.find("## " + students[i].id + " " + students[i].name + "\n", md_at);
        ASSERT_NE(md_at, std::string::npos) << md;
        tex_at = tex.find("\\section*{ " + students[i].id + " " + students[i].name + " }", tex_at);
        ASSERT_NE(tex_at, std::string::npos) << tex;
        for (std::size_t n = 0; n < variants[i].items.size(); ++n) {
            const SolvedExercise& item = variants[i].items[n];
            const Expr answer = answer_expression(item.solution.answer);
            // Number, id, points and the final answer, as the answer keys write it (no steps).
            PrintOptions markdown;
            markdown.latex_breaks = false;
            const std::string md_line = fmt::format("| {} | {} | {} | {} |\n", n + 1, item.exercise.id, item.points,
                                                    markdown_math(print(answer, Syntax::Latex, markdown)));
            md_at = md.find(md_line, md_at);
            EXPECT_NE(md_at, std::string::npos) << md_line << md;
            const std::string tex_id = std::regex_replace(item.exercise.id, std::regex("-"), "-{}"); // no en dash
            const std::string tex_line = fmt::format("{}&{}&{}&{{ ${}$ }}\\\\\n", n + 1, tex_id, item.points,
                                                     print(answer, Syntax::Latex));
            tex_at = tex.find(tex_line, tex_at);
            EXPECT_NE(tex_at, std::string::npos) << tex_line << tex;
        }
    }
    EXPECT_EQ(count_of(md, "\n| "), 3U * (1U + 3U)); // a header row and a row per exercise each, no steps
    EXPECT_EQ(md.find("Step"), std::string::npos);
    EXPECT_THROW((void)render_class_key(sample_header(), variants, DocumentFormat::Html, templates), std::invalid_argument);
}

TEST(SheetDocuments, AnExamWorksheetHasTheInstructionsAndNoRules) {
    const TemplateSet templates = TemplateSet::built_in();
    const SheetVariant variant = make_variant(Difficulty::Easy, 5, 1, Student{"s1", "Ada"}, {"norm", "rotate"});
    SheetHeader exam = sample_header();
    exam.exam = true;
    const std::string instructions(phrase("sheet.exam_instructions"));
    for (const DocumentFormat format : {DocumentFormat::Markdown, DocumentFormat::Latex, DocumentFormat::Html}) {
        SCOPED_TRACE(static_cast<int>(format));
        const std::string normal = render_worksheet(sample_header(), variant, format, templates);
        const std::string exam_sheet = render_worksheet(exam, variant, format, templates);
        // The chapter's formulas: the norm's sum of squares, the rotation v' = q v q~.
        for (const std::string formula : {"x^2 + y^2 + z^2", "is the vector part of"}) {
            EXPECT_NE(normal.find(formula), std::string::npos) << formula;
            EXPECT_EQ(exam_sheet.find(formula), std::string::npos) << formula;
        }
        std::string line = instructions; // LaTeX escapes the commas, which the preamble makes active
        if (format == DocumentFormat::Latex) line = std::regex_replace(line, std::regex(","), ",{}");
        EXPECT_EQ(normal.find(line), std::string::npos);
        EXPECT_EQ(count_of(exam_sheet, line), 1U);
        // The exercises are the same.
        for (const auto& item : variant.items) {
            const std::string prompt = render_prompt(item.exercise, format == DocumentFormat::Latex ? PromptSyntax::Latex
                                                                    : format == DocumentFormat::Html ? PromptSyntax::Html
                                                                                                      : PromptSyntax::Markdown);
            EXPECT_NE(exam_sheet.find(prompt), std::string::npos);
        }
        // The answer key, for the teacher, keeps its rules.
        EXPECT_EQ(render_answer_key(exam, variant, format, templates), render_answer_key(sample_header(), variant, format, templates));
    }
}

TEST(TemplateSet, BuiltInTemplatesParseAndAreListed) {
    const TemplateSet templates = TemplateSet::built_in();
    const std::vector<std::string> expected{"html/answer-key.mustache", "html/answer-preview.mustache",
                                            "html/answer-style.mustache", "html/homework-csv.mustache",
                                            "html/homework-script.mustache", "html/homework-style.mustache",
                                            "html/practice-script.mustache",
                                            "html/practice-style.mustache", "html/practice.mustache",
                                            "html/script.mustache",     "html/style.mustache",
                                            "html/worksheet.mustache",  "md/answer-key.mustache",   "md/class-key.mustache",
                                            "md/worksheet.mustache",    "tex/answer-key.mustache",  "tex/class-key.mustache",
                                            "tex/header.mustache",      "tex/preamble.mustache",    "tex/worksheet-body.mustache",
                                            "tex/worksheet.mustache"};
    EXPECT_EQ(templates.names(), expected);
    for (const auto& name : expected) {
        EXPECT_EQ(templates.origin(name), "built-in");
        EXPECT_FALSE(templates.text(name).empty());
        // Each documents its variables in a comment at the top.
        EXPECT_TRUE(templates.text(name).starts_with("{{! " + name + ":")) << name;
    }
    EXPECT_THROW((void)templates.text("md/missing.mustache"), Error);
}

TEST(TemplateSet, RenderUsesCustomEscapeAndPartialsOfTheSet) {
    const fs::path folder = template_folder("render", {{"md/worksheet.mustache", "{{title}}|{{{title}}}|{{> greeting}}|{{#list}}{{.}},{{/list}}|{{#none}}x{{/none}}"},
                                                       {"md/greeting.mustache", "hello {{title}}"}});
    const TemplateSet templates = TemplateSet::from_directory(folder);
    const nlohmann::json data{{"title", "a&b"}, {"list", {1, 2, 3}}, {"none", nullptr}};
    const auto escape = [](const std::string& s) { return "<" + s + ">"; };
    EXPECT_EQ(templates.render("md/worksheet.mustache", data, escape), "<a&b>|a&b|hello <a&b>|<1>,<2>,<3>,|");
}

TEST(TemplateSet, ADirectoryOverridesOnlyTheTemplatesItHas) {
    const fs::path folder = template_folder(
        "override", {{"md/worksheet.mustache", "# {{title}} for {{school}}\n{{#sections}}{{#items}}{{number}}. {{{prompt}}}\n{{/items}}{{/sections}}"},
                     {"tex/header.mustache", "\\begin{center}CUSTOM HEADER {{title}}\\end{center}\n"},
                     {"README.txt", "not a template"}});
    const TemplateSet custom = TemplateSet::from_directory(folder);
    const TemplateSet built_in = TemplateSet::built_in();
    EXPECT_EQ(custom.origin("md/worksheet.mustache"), (folder / "md/worksheet.mustache").string());
    EXPECT_EQ(custom.origin("md/answer-key.mustache"), "built-in");

    SheetHeader header = sample_header();
    header.title = "Week 3 & 4";
    const SheetVariant variant = make_variant(Difficulty::Easy, 3, 1, Student{"s", "Sam"}, {"norm", "dot"});
    const std::string md = render_worksheet(header, variant, DocumentFormat::Markdown, custom);
    EXPECT_TRUE(md.starts_with("# Week 3 \\& 4 for Springfield High\n1. Calculate") ||
                md.starts_with("# Week 3 \\& 4 for Springfield High\n1. Find") ||
                md.starts_with("# Week 3 \\& 4 for Springfield High\n1. What"))
        << md;
    EXPECT_EQ(count_of(md, "\n"), 1 + variant.items.size());
    // The answer key was not overridden.
    EXPECT_EQ(render_answer_key(header, variant, DocumentFormat::Markdown, custom),
              render_answer_key(header, variant, DocumentFormat::Markdown, built_in));
    // A partial overridden alone is used by the built-in templates that include it.
    const std::string tex = render_worksheet(header, variant, DocumentFormat::Latex, custom);
    EXPECT_NE(tex.find("\\begin{center}CUSTOM HEADER Week 3 \\& 4\\end{center}"), std::string::npos);
    EXPECT_NE(tex.find("\\begin{document}"), std::string::npos);
    EXPECT_EQ(tex.find("\\Large\\bfseries"), std::string::npos);
}

TEST(TemplateSet, BrokenTemplatesGiveAClearError) {
    const fs::path folder = template_folder("broken", {{"md/answer-key.mustache", "# {{title}}\n{{#sections}}\n## {{title}}\n"}});
    try {
        (void)TemplateSet::from_directory(folder);
        FAIL() << "a template with an unclosed section was accepted";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find((folder / "md/answer-key.mustache").string()), std::string::npos) << message;
        EXPECT_NE(message.find("not a valid mustache template"), std::string::npos) << message;
        EXPECT_NE(message.find("Unclosed section \"sections\""), std::string::npos) << message;
        EXPECT_NE(message.find("(line 2)"), std::string::npos) << message;
    }
    const fs::path unclosed = template_folder("unclosed-tag", {{"tex/header.mustache", "ok\n{{title"}});
    EXPECT_THROW((void)TemplateSet::from_directory(unclosed), Error);
}

TEST(TemplateSet, MisplacedMissingAndUnknownTemplatesAreErrors) {
    const fs::path flat = template_folder("flat", {{"worksheet.mustache", "{{title}}"}});
    try {
        (void)TemplateSet::from_directory(flat);
        FAIL() << "a template outside md/ and tex/ was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("templates go in md/, tex/ or html/"), std::string::npos) << e.what();
    }
    try {
        (void)TemplateSet::from_directory(template_folder("gone", {}) / "no-such-folder");
        FAIL() << "a missing directory was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no such templates directory"), std::string::npos) << e.what();
    }
    const fs::path missing_partial = template_folder("missing-partial", {{"md/worksheet.mustache", "{{> nowhere}}"}});
    const TemplateSet templates = TemplateSet::from_directory(missing_partial);
    try {
        (void)render_worksheet(sample_header(), make_variant(Difficulty::Easy, 1, 1, std::nullopt, {"norm"}),
                               DocumentFormat::Markdown, templates);
        FAIL() << "a partial that names no template was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("{{> nowhere}} names no template (looked for md/nowhere.mustache)"), std::string::npos)
            << e.what();
    }
}

TEST(TemplateSet, PartialsThatIncludeEachOtherAreAnError) {
    const fs::path folder = template_folder("cycle", {{"tex/header.mustache", "{{> title-block}}"},
                                                      {"tex/title-block.mustache", "{{title}} {{> tex/header.mustache}}"}});
    const TemplateSet templates = TemplateSet::from_directory(folder);
    try {
        (void)render_worksheet(sample_header(), make_variant(Difficulty::Easy, 1, 1, std::nullopt, {"norm"}),
                               DocumentFormat::Latex, templates);
        FAIL() << "a cycle of partials was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("partials include each other without end: tex/worksheet.mustache -> "
                                             "tex/worksheet-body.mustache -> tex/header.mustache -> "
                                             "tex/title-block.mustache -> tex/header.mustache"),
                  std::string::npos)
            << e.what();
    }
}

TEST(TemplateSet, UnreadableFileIsAnError) {
    // A link to nowhere cannot be read, even by root.
    const fs::path folder = template_folder("unreadable", {{"md/answer-key.mustache", "{{title}}"}});
    fs::create_symlink(folder / "md/nowhere", folder / "md/worksheet.mustache");
    try {
        (void)TemplateSet::from_directory(folder);
        FAIL() << "an unreadable template was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), (folder / "md/worksheet.mustache").string() + ": cannot read the template");
    }
}

// The CI criterion: a sheet of all sections at every difficulty compiles, and
// its answer key has no line more than 10pt too wide.
class LatexLayout : public ::testing::TestWithParam<Difficulty> {};

TEST_P(LatexLayout, AllSectionsCompileWithoutOverfullLines) {
    const auto program = pdflatex();
    QTUTOR_REQUIRE_TOOL(program.has_value(), "pdflatex");
    const Difficulty difficulty = GetParam();
    const TemplateSet templates = TemplateSet::built_in();
    for (const std::uint64_t seed : {1U, 2U}) {
        const SheetVariant variant = make_variant(difficulty, seed, 3, Student{"s-" + std::to_string(seed), "Ada"});
        ASSERT_EQ(variant.items.size(), 42U);
        const std::string stem = "layout-" + std::string(difficulty_name(difficulty)) + "-" + std::to_string(seed);
        for (const auto& [document, tex] : std::vector<std::pair<std::string, std::string>>{
                 {"answer-key", render_answer_key(sample_header(), variant, DocumentFormat::Latex, templates)},
                 {"worksheet", render_worksheet(sample_header(), variant, DocumentFormat::Latex, templates)}}) {
            SCOPED_TRACE(stem + "-" + document);
            const auto run = qtutor::testing::compile_latex(*program, tex, stem + "-" + document);
            ASSERT_EQ(run.status, 0) << run.log.substr(run.log.size() > 3000 ? run.log.size() - 3000 : 0);
            EXPECT_EQ(run.log.find("\n! "), std::string::npos);
            const auto widths = qtutor::testing::overfull_hbox_widths(run.log);
            const double widest = widths.empty() ? 0.0 : *std::max_element(widths.begin(), widths.end());
            EXPECT_LE(widest, 10.0) << qtutor::testing::overfull_report(run.log, 10.0);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(EveryDifficulty, LatexLayout, ::testing::ValuesIn(all_difficulties),
                         [](const ::testing::TestParamInfo<Difficulty>& param) { return std::string(difficulty_name(param.param)); });

TEST(LatexLog, OverfullWidthsAreRead) {
    const std::string log = "Overfull \\hbox (12.3pt too wide) in paragraph at lines 1--2\nx\n"
                            "Underfull \\hbox (badness 10000)\nOverfull \\hbox (0.5pt too wide) detected at line 9\n";
    EXPECT_EQ(qtutor::testing::overfull_hbox_widths(log), (std::vector<double>{12.3, 0.5}));
    EXPECT_NE(qtutor::testing::overfull_report(log, 10.0).find("12.3pt"), std::string::npos);
    EXPECT_EQ(qtutor::testing::overfull_report(log, 20.0), "");
}
