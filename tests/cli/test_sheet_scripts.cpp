// Names in any script on paper: `qtutor sheet --formats pdf` for a roster of
// Chinese, Greek, Cyrillic, Vietnamese, Arabic, Hebrew and Swedish names, read
// back with pdftotext; and what happens when a name has a character no font has.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/required_tool.hpp"
#include "support/run_process.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;
using qtutor::testing::ProcessResult;
using qtutor::testing::run_process;

namespace {

bool have_program(const std::string& name) {
    return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

ProcessResult sheet(std::vector<std::string> args, const std::vector<std::string>& environment = {}) {
    args.insert(args.begin(), "sheet");
    args.push_back("--quiet");
    return run_process(QTUTOR_BINARY, args, {}, environment);
}

fs::path write_roster(const std::string& name, const std::string& text) {
    const fs::path p = qtutor::testing::scratch_folder("scripts-roster-" + name) / "roster.csv";
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

// pdftotext's text in Unicode's NFKC form, with the bidirectional marks it puts
// around a right-to-left run (U+202A to U+202E) taken out and every run of white
// space made one space. (pdftotext reads some Arabic letters as their
// presentation forms, ﺭ for ر, which NFKC maps back; the names are NFKC already.)
std::string pdf_words(const fs::path& pdf) {
    const std::string text =
        run_process("/usr/bin/python3",
                    {"-c", "import sys, unicodedata; sys.stdout.write(unicodedata.normalize('NFKC', sys.stdin.read()))"},
                    run_process("/usr/bin/pdftotext", {pdf.string(), "-"}).out)
            .out;
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text.compare(i, 2, "\xE2\x80") == 0 && i + 2 < text.size() &&
            static_cast<unsigned char>(text[i + 2]) >= 0xAA && static_cast<unsigned char>(text[i + 2]) <= 0xAE) {
            i += 2;
            continue;
        }
        const bool space = text[i] == ' ' || text[i] == '\n' || text[i] == '\f' || text[i] == '\t';
        if (space) {
            if (!out.empty() && out.back() != ' ') out += ' ';
        } else {
            out += text[i];
        }
    }
    return out;
}

// pdfinfo's Producer: "pdfTeX-…" or "LuaTeX-…".
std::string producer(const fs::path& pdf) {
    const std::string info = run_process("/usr/bin/pdfinfo", {pdf.string()}).out;
    const std::size_t at = info.find("Producer:");
    if (at == std::string::npos) return "";
    const std::size_t start = info.find_first_not_of(' ', at + 9);
    return info.substr(start, info.find('\n', start) - start);
}

struct Pupil {
    std::string id;
    std::string name;
    bool latin; // pdflatex's fonts have every letter
};

const std::vector<Pupil> pupils = {
    {"s01", "李娜", false},
    {"s02", "Ελένη Παπαδοπούλου", false}, // π: a letter of the name, not the number
    {"s03", "Амира Хаддад", false},
    {"s04", "Nguyễn Thị Hương", false},
    {"s05", "Jonas Öberg", true},
    {"s06", "سارة أحمد", false},
    {"s07", "דוד לוי", false},
};

} // namespace

TEST(SheetScripts, EveryPdfShowsEachNameAsWritten) {
    QTUTOR_REQUIRE_TOOL(have_program("pdflatex") && have_program("lualatex"), "pdflatex and lualatex");
    QTUTOR_REQUIRE_TOOL(have_program("pdftotext") && have_program("pdfinfo"), "pdftotext and pdfinfo");
    std::string roster = "id,name\n";
    for (const Pupil& p : pupils) roster += p.id + "," + p.name + "\n";
    const fs::path out = qtutor::testing::scratch_folder("scripts-class") / "out";
    const auto r = sheet({"--out", out.string(), "--students", write_roster("class", roster).string(), "--sections",
                          "norm", "--count", "1", "--formats", "pdf"});
    ASSERT_EQ(r.status, 0) << r.err;
    for (const Pupil& p : pupils) {
        for (const char* document : {"worksheet.pdf", "answer-key.pdf"}) {
            const fs::path pdf = out / p.id / document;
            EXPECT_NE(pdf_words(pdf).find(p.name), std::string::npos) << pdf << ":\n" << pdf_words(pdf);
            // pdflatex wherever its fonts do, LuaLaTeX only where they do not.
            EXPECT_EQ(producer(pdf).starts_with("pdfTeX"), p.latin) << pdf << ": " << producer(pdf);
        }
    }
    for (const char* joined : {"worksheets.pdf", "answer-keys.pdf", "class-key.pdf"}) {
        const std::string words = pdf_words(out / joined);
        for (const Pupil& p : pupils) EXPECT_NE(words.find(p.name), std::string::npos) << joined << ": " << p.name;
    }
}

TEST(SheetScripts, ACharacterNoFontHasStopsTheRunNamingIt) {
    QTUTOR_REQUIRE_TOOL(have_program("pdflatex") && have_program("lualatex"), "pdflatex and lualatex");
    const fs::path out = qtutor::testing::scratch_folder("scripts-no-font") / "out";
    const fs::path roster = write_roster("no-font", "id,name\ns01,Ana\ns02,\xF0\x93\x80\x80 Ra\n"); // U+13000
    const auto r = sheet({"--out", out.string(), "--students", roster.string(), "--sections", "norm", "--count", "1",
                          "--formats", "md,pdf"});
    EXPECT_EQ(r.status, 2);
    // Either of s02's documents may be the first to fail.
    EXPECT_TRUE(r.err.starts_with("qtutor: error: lualatex failed on s02/")) << r.err;
    EXPECT_TRUE(r.err.ends_with(".pdf: no font of qtutor's PDFs has the character \xF0\x93\x80\x80 (U+13000)\n"))
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "nothing is written, not even a log";
}

TEST(SheetScripts, WithoutLuaLaTeXANameThatNeedsItIsAClearMessage) {
    QTUTOR_REQUIRE_TOOL(have_program("pdflatex"), "pdflatex");
    // A PATH with pdflatex and no lualatex on it.
    const fs::path bin = qtutor::testing::scratch_folder("scripts-no-lualatex");
    fs::create_symlink("/usr/bin/pdflatex", bin / "pdflatex");
    const fs::path out = bin / "out";
    const auto r = sheet({"--out", out.string(), "--students", write_roster("no-lualatex", "id,name\ns01,李娜\n").string(),
                          "--sections", "norm", "--count", "1", "--formats", "pdf"},
                         {"PATH=" + bin.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.err.starts_with("qtutor: error: pdflatex failed on s01/")) << r.err;
    EXPECT_NE(r.err.find(".pdf: Package qtutor Error: 李 needs LuaLaTeX"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("lualatex prints it, and is not installed (scripts/install-deps --pdf installs it)"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out / "s01/worksheet.pdf"));
}
