#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "qtutor/render/key/answer_key_json.hpp"
#include "qtutor/render/sheet/katex_assets.hpp"
#include "qtutor/render/sheet/sheet_documents.hpp"
#include "qtutor/render/sheet/template_set.hpp"
#include "qtutor/render/text/csv_text.hpp"
#include "qtutor/web_module/web_module.hpp"
#include "render/sheet_fixtures.hpp"
#include "support/latex_compile.hpp"
#include "support/required_tool.hpp"
#include "support/run_process.hpp"

// The HTML worksheet as homework in the browser (templates/html/homework-*.mustache):
// an answer box per exercise, no answer of the key anywhere in the page, the
// module for "Read as" only when the program has it, and the CSV its script writes
// equal to csv_field's, the writer whose reader `qtutor grade` uses.
using namespace qtutor;
using qtutor::testing::count_of;
using qtutor::testing::make_variant;
using qtutor::testing::sample_header;
using nlohmann::json;

namespace fs = std::filesystem;

namespace {

// The value of attribute `name` of the first element after `from` that has it.
std::vector<double> values_of(const json& value) {
    std::vector<double> out;
    if (value.is_number()) out.push_back(value.get<double>());
    if (value.is_array() || value.is_object()) {
        for (const json& x : value) {
            for (const double v : values_of(x)) out.push_back(v);
        }
    }
    return out;
}

std::string attribute(const std::string& page, const std::string& name, std::size_t from = 0) {
    const std::string open = " " + name + "=\"";
    const std::size_t at = page.find(open, from);
    if (at == std::string::npos) return "<none>";
    const std::size_t start = at + open.size();
    return page.substr(start, page.find('"', start) - start);
}

// The texts of a key's answer that a page giving it away would hold: the exact
// answer as the key writes it (ASCII, Unicode, LaTeX) and each value as the key's
// JSON writes the double. Short texts ("5") are left out: they stand anywhere.
std::vector<std::string> answer_texts(const json& item) {
    std::vector<std::string> out;
    const json& answer = item.at("answer");
    for (const char* form : {"ascii", "text", "latex"}) {
        const std::string text = answer.at(form).get<std::string>();
        if (text.size() >= 6) out.push_back(text);
    }
    for (const double v : values_of(answer.at("value"))) {
        if (std::abs(v - std::round(v)) > 1e-9) out.push_back(json(v).dump()); // an integer: digits any page has
    }
    return out;
}

// Each value of the answer that is not an integer, rounded as a student would write it.
std::vector<std::string> decimal_texts(const json& item) {
    std::vector<std::string> out;
    for (const double v : values_of(item.at("answer").at("value"))) {
        if (std::abs(v - std::round(v)) > 1e-9) {
            out.push_back(fmt::format("{:.4f}", v));
            out.push_back(fmt::format("{:.3f}", v));
        }
    }
    return out;
}

// The page without the assets every page carries alike (KaTeX's style and script,
// the module), which hold no sheet's answers but many digits. Each must be there.
std::string without_assets(std::string page) {
    for (const std::string_view asset : {std::string_view(katex_style()), katex_script(), web_module::script()}) {
        if (asset.empty()) continue;
        const std::size_t at = page.find(asset);
        EXPECT_NE(at, std::string::npos) << "an asset is missing";
        if (at != std::string::npos) page.erase(at, asset.size());
    }
    return page;
}

} // namespace

TEST(HomeworkPage, EachExerciseHasALabelledAnswerBoxAndThePageAHandInButton) {
    const TemplateSet templates = TemplateSet::built_in();
    const SheetVariant variant = make_variant(Difficulty::Medium, 5, 1, Student{"s-17", "Ada Lovelace"});
    const std::string page = render_worksheet(sample_header(), variant, DocumentFormat::Html, templates);
    const std::size_t n = variant.items.size();
    EXPECT_EQ(count_of(page, "<article class=\"exercise\""), n);
    EXPECT_EQ(count_of(page, "name=\"answer\""), n);
    for (std::size_t i = 1; i <= n; ++i) {
        const std::string box = fmt::format("<input id=\"answer-{}\" name=\"answer\" type=\"text\"", i);
        const std::size_t at = page.find(box);
        ASSERT_NE(at, std::string::npos) << i;
        // Inside its article, after the room to work, with its label and its preview.
        const std::size_t article = page.rfind("<article ", at);
        EXPECT_EQ(attribute(page, "data-id", article), variant.items[i - 1].exercise.id);
        EXPECT_LT(page.find("<div class=\"work\"", article), at);
        EXPECT_LT(at, page.find("</article>", article));
        EXPECT_NE(page.find(fmt::format("<label for=\"answer-{}\">Answer<span class=\"visually-hidden\"> to exercise {}</span></label>", i, i)),
                  std::string::npos);
        EXPECT_NE(page.find(fmt::format("<p class=\"read-as\" id=\"read-{}\" data-role=\"read\"></p>", i)), std::string::npos);
    }
    EXPECT_EQ(count_of(page, "<button type=\"button\" data-action=\"download\">Download my answers</button>"), 1u);
    // Homework: no verdict, no check, no hint, no solution, no key item.
    for (const char* practice : {"data-role=\"verdict\"", "data-action=\"check\"", "data-action=\"hint\"",
                                 "data-action=\"solution\"", "data-role=\"item\"", "application/json"}) {
        EXPECT_EQ(page.find(practice), std::string::npos) << practice;
    }
    // The roster's student: the CSV's student id, no box to type one.
    EXPECT_EQ(attribute(page, "data-student-id"), "s-17");
    EXPECT_EQ(page.find("name=\"student_id\""), std::string::npos);
    // Print: the hand-in part (the button) and the preview hidden, the answer box kept.
    const std::size_t print = page.rfind("@media print");
    ASSERT_NE(print, std::string::npos);
    EXPECT_NE(page.find(".how, .read-as, .hand-in { display: none; }", print), std::string::npos);
    EXPECT_NE(page.find(".answer-row input { border: 0; border-bottom: 1px solid #000;", print), std::string::npos);
}

TEST(HomeworkPage, EachStudentAndSheetHasItsOwnStorageAndAPageWithoutARosterAsksForTheId) {
    const TemplateSet templates = TemplateSet::built_in();
    const SheetHeader header = sample_header();
    const auto key_of = [&](const SheetVariant& v, const SheetHeader& h) {
        return attribute(render_worksheet(h, v, DocumentFormat::Html, templates), "data-storage-key");
    };
    const SheetVariant ana = make_variant(Difficulty::Easy, 9, 1, Student{"s01", "Ana"}, {"norm"});
    const SheetVariant bo = make_variant(Difficulty::Easy, 9, 1, Student{"s02", "Bo"}, {"norm"});
    EXPECT_EQ(key_of(ana, header), "qtutor-homework:Quaternions: homework 3:s01:9");
    EXPECT_EQ(key_of(bo, header), "qtutor-homework:Quaternions: homework 3:s02:9");
    SheetHeader other = header;
    other.title = "Homework 4";
    EXPECT_EQ(key_of(ana, other), "qtutor-homework:Homework 4:s01:9");
    const SheetVariant anonymous = make_variant(Difficulty::Easy, 9, 1, std::nullopt, {"norm"});
    const std::string page = render_worksheet(header, anonymous, DocumentFormat::Html, templates);
    EXPECT_EQ(attribute(page, "data-student-id"), "");
    EXPECT_NE(page.find("<label for=\"student-id\">Your student ID</label> <input id=\"student-id\" name=\"student_id\""),
              std::string::npos);
}

TEST(HomeworkPage, ThePageCarriesNoAnswerOfTheKey) {
    const TemplateSet templates = TemplateSet::built_in();
    const SheetVariant variant = make_variant(Difficulty::Hard, 31, 1, Student{"s01", "Ana"});
    const SheetHeader header = sample_header();
    const std::string whole_page = render_worksheet(header, variant, DocumentFormat::Html, templates);
    const std::string page = without_assets(whole_page);
    EXPECT_LT(page.size(), 100'000u) << "more than KaTeX and the module left out";
    // The practice page carries the key: there the same search finds every text.
    const std::string practice = practice_pages_available() ? render_practice_page(header, variant, templates) : "";
    std::size_t looked_for = 0;
    for (std::size_t i = 0; i < variant.items.size(); ++i) {
        const json item = answer_key_item(variant.items[i], static_cast<int>(i) + 1, {}, header.rules);
        const std::string id = item.at("id").get<std::string>();
        for (const std::string& text : answer_texts(item)) {
            ++looked_for;
            EXPECT_EQ(page.find(text), std::string::npos) << id << ": the worksheet holds " << text;
            // The practice page, which carries the key, holds every one of them (as JSON text).
            const std::string as_json = json(text).dump();
            if (!practice.empty()) {
                EXPECT_NE(practice.find(as_json.substr(1, as_json.size() - 2)), std::string::npos) << id << ": " << text;
            }
        }
        for (const std::string& text : decimal_texts(item)) {
            ++looked_for;
            EXPECT_EQ(page.find(text), std::string::npos) << id << ": the worksheet holds " << text;
        }
    }
    EXPECT_GT(looked_for, 3 * variant.items.size());
}

TEST(HomeworkPage, WithTheModuleTheBoxesReadAsTheyAreTypedAndWithoutItThePageStillWorks) {
    const TemplateSet templates = TemplateSet::built_in();
    const SheetVariant variant = make_variant(Difficulty::Easy, 3, 1, Student{"s01", "Ana"}, {"norm", "product"});
    const std::string page = render_worksheet(sample_header(), variant, DocumentFormat::Html, templates);
    const std::size_t scripts = count_of(page, "<script>");
    EXPECT_EQ(count_of(page, "</script>"), scripts);
    EXPECT_NE(page.find("csvRecord([\"student_id\", \"item\", \"answer\"])"), std::string::npos);
    EXPECT_NE(page.find("body.setAttribute(\"data-ready\", \"true\")"), std::string::npos);
    if (practice_pages_available()) {
        // KaTeX, the module (the same bytes as in a practice page), the page's own.
        EXPECT_EQ(scripts, 3u);
        EXPECT_NE(page.find("<script>" + std::string(web_module::script()) + "</script>"), std::string::npos);
        EXPECT_NE(page.find("var createQtutorCore"), std::string::npos);
        EXPECT_NE(page.find("\u201cRead as\u201d shows how it reads"), std::string::npos);
    } else {
        // Built without the module (-DQTUTOR_WEB_MODULE=OFF, the sanitizer builds): the
        // boxes, their storage and the download, no reader and no promise of one.
        EXPECT_EQ(scripts, 2u);
        EXPECT_EQ(page.find("var createQtutorCore"), std::string::npos);
        EXPECT_EQ(page.find("Read as\u201d shows"), std::string::npos);
        EXPECT_NE(page.find("Type each answer in its box; there are no verdicts here."), std::string::npos);
        EXPECT_EQ(count_of(page, "name=\"answer\""), variant.items.size());
    }
}

TEST(HomeworkPage, TheScriptWritesEachCsvFieldAsCsvFieldDoes) {
    const auto node = qtutor::testing::find_on_path("node");
    QTUTOR_REQUIRE_TOOL(node, "node");
    // Texts that need quoting, guarding or neither; the formulas of OWASP's list.
    const std::vector<std::string> fields = {
        "", "s01", "[1, 2, 3, 4]", "a = 5, v = (3, 1, 7)", "say \"hi\"", " lead", "trail ", "\ttab", "=1+2",
        "+3", "-2", "-0.5", "+.5", "5.", ".", "-", "+", "-1/2", "-[1, 2, 3, 4]", "@SUM(A1)", "\rx", "'=x",
        "''-1/2", "'", "''", "'5", "-1.2.3", "=HYPERLINK(\"http://x\",\"y\")", "θ ≈ 65.9°", "√2/2, 0, 0, √2/2",
        "line\nbreak", "O'Brien, \"Jo\""};
    // The partial as the page has it: without its leading {{! comment }}, which mustache drops.
    std::string partial(TemplateSet::built_in().text("html/homework-csv.mustache"));
    ASSERT_TRUE(partial.starts_with("{{!"));
    partial.erase(0, partial.find("}}\n") + 3);
    const fs::path folder = qtutor::testing::scratch_folder("homework-csv");
    std::ofstream(folder / "csv.js", std::ios::binary)
        << partial << "const fields = " << json(fields).dump() << ";\n"
        << "process.stdout.write(JSON.stringify({fields: fields.map(csvField), record: csvRecord(fields)}));\n";
    const auto result = qtutor::testing::run_process(node->string(), {(folder / "csv.js").string()});
    ASSERT_EQ(result.status, 0) << result.err;
    const json got = json::parse(result.out);
    std::string record;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        EXPECT_EQ(got.at("fields").at(i).get<std::string>(), csv_field(fields[i])) << json(fields[i]).dump();
        record += (i == 0 ? "" : ",") + csv_field(fields[i]);
    }
    EXPECT_EQ(got.at("record").get<std::string>(), record + "\n");
}
