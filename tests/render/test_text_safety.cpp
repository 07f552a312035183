// Text written for spreadsheets and terminals (render/text): formulas
// neutralised in CSV, control characters escaped, long lines cut around the caret.
#include <string>

#include <gtest/gtest.h>

#include "qtutor/render/text/csv_text.hpp"
#include "qtutor/render/text/text_width.hpp"

using namespace qtutor;

TEST(CsvField, FormulasGetAQuoteInFrontAndNumbersStayNumbers) {
    EXPECT_EQ(csv_field("=HYPERLINK(\"http://x\",\"y\")"), "\"'=HYPERLINK(\"\"http://x\"\",\"\"y\"\")\"");
    EXPECT_EQ(csv_field("+cmd"), "'+cmd");
    EXPECT_EQ(csv_field("@SUM(1)"), "'@SUM(1)");
    EXPECT_EQ(csv_field("-2+3"), "'-2+3");
    EXPECT_EQ(csv_field("-"), "'-");
    EXPECT_EQ(csv_field("\tx"), "'\tx");
    EXPECT_EQ(csv_field("\rx"), "\"'\rx\"");
    // Plain numbers are shown as numbers by any spreadsheet: no quote.
    EXPECT_EQ(csv_field("-2"), "-2");
    EXPECT_EQ(csv_field("-0.5"), "-0.5");
    EXPECT_EQ(csv_field("+3"), "+3");
    EXPECT_EQ(csv_field("-.5"), "-.5");
    EXPECT_EQ(csv_field("Ana"), "Ana");
    EXPECT_EQ(csv_field("'=x"), "''=x"); // a ' that would be read as a guard gets one of its own
    EXPECT_EQ(csv_field("O'Brien"), "O'Brien");
    EXPECT_EQ(csv_field("'quoted'"), "'quoted'");
}

TEST(CsvField, TheQuoteComesOffAgainOnReading) {
    for (const std::string text : {"=1+1", "+cmd", "@SUM(1)", "-2+3", "\tx", "-2", "Ana", "'", "'=x", "''=x"}) {
        std::string written = csv_field(text);
        if (written.front() == '"') written = written.substr(1, written.size() - 2);
        std::string unquoted;
        for (std::size_t i = 0; i < written.size(); ++i) {
            unquoted += written[i];
            if (written[i] == '"') ++i;
        }
        EXPECT_EQ(std::string(csv_unguarded(unquoted)), text) << text;
    }
}

TEST(TerminalText, ControlCharactersAreShownEscaped) {
    EXPECT_EQ(terminal_text("\x1b]52;c;aGk=\x07"), "\\x1b]52;c;aGk=\\x07");
    EXPECT_EQ(terminal_text("a\x7f" "b"), "a\\x7fb");
    EXPECT_EQ(terminal_text("\xC2\x9B" "2J"), "\\u009b2J"); // C1 CSI
    EXPECT_EQ(terminal_text("\x9B" "2J"), "\\x9b2J");       // a lone byte that is not UTF-8
    EXPECT_EQ(terminal_text("tab\tand\nnewline"), "tab\tand\nnewline");
    EXPECT_EQ(terminal_text("q\u0303 \u221A2 Zo\u00EB"), "q\u0303 \u221A2 Zo\u00EB");
}

TEST(TextWithCaret, TheCaretStandsUnderTheEscapedCharacter) {
    EXPECT_EQ(text_with_caret("1 + x", 4), "  1 + x\n      ^\n");
    EXPECT_EQ(text_with_caret("\x1b[1", 1), "  \\x1b[1\n      ^\n");
    EXPECT_EQ(text_with_caret("\u221A2 x", 5), "  \u221A2 x\n     ^\n");
    EXPECT_EQ(text_with_caret("ab", 2), "  ab\n    ^\n");
}

TEST(TextWithCaret, ALongLineIsCutToAWindowAroundTheCaret) {
    const std::string text = std::string(60'000, 'a') + "X" + std::string(60'000, 'b');
    const std::string shown = text_with_caret(text, 60'000);
    const std::string line = shown.substr(0, shown.find('\n'));
    const std::string caret = shown.substr(shown.find('\n') + 1);
    EXPECT_EQ(line, "  …" + std::string(40, 'a') + "X" + std::string(39, 'b') + "…");
    EXPECT_EQ(caret, std::string(2 + 1 + 40, ' ') + "^\n");
    // At the start: no … on the left.
    const std::string start = text_with_caret(text, 0);
    EXPECT_EQ(start.substr(0, start.find('\n')), "  " + std::string(80, 'a') + "…");
    EXPECT_EQ(start.substr(start.find('\n') + 1), "  ^\n");
    // Past the end: the caret after the last character.
    const std::string end = text_with_caret(text, text.size());
    EXPECT_EQ(end.substr(0, end.find('\n')), "  …" + std::string(40, 'b'));
    EXPECT_EQ(end.substr(end.find('\n') + 1), std::string(2 + 1 + 40, ' ') + "^\n");
}
