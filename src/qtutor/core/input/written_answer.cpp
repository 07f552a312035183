#include "qtutor/core/input/input_parser.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "qtutor/core/input/expression_parser.hpp"

namespace qtutor {

namespace {

using namespace detail;

// Answers of any shape as students write them: numbers and sums, bracketed
// lists of them and LaTeX matrices, and an angle unit.
class AnswerParser : public ExpressionParser {
public:
    explicit AnswerParser(std::string_view text) : ExpressionParser(text) {}

    WrittenAnswer written_answer() {
        expect_input("an answer");
        m_mode = Mode::Answer;
        WrittenAnswer answer;
        answer.item = written_item();
        const AngleMark mark = angle_mark(answer.unit_position);
        answer.unit = mark == AngleMark::Degrees   ? WrittenAngleUnit::Degrees
                      : mark == AngleMark::Radians ? WrittenAngleUnit::Radians
                                                   : WrittenAngleUnit::None;
        expect_end("the answer");
        return answer;
    }

private:
    bool at_command(std::string_view name) const { return at(TokenKind::Command) && peek().text == name; }

    // One item: a LaTeX matrix, a bracketed list, or a number or i j k sum.
    WrittenItem written_item() {
        // Lists nest through here only, so their depth is bounded here (factor() bounds the rest).
        if (m_depth >= max_depth) fail("the expression is nested too deeply", peek().begin);
        ++m_depth;
        WrittenItem item;
        if (at_command("begin")) {
            item = environment();
        } else if (starts_vector()) {
            item = written_list();
        } else {
            item.begin = peek().begin;
            // Each number or sum has its own units: [i, j] repeats no unit within one sum.
            const unsigned saved_units = m_seen_units;
            m_seen_units = 0;
            const Value v = sum();
            m_seen_units = saved_units;
            item.end = m_last_end;
            item.parts = v.parts;
            item.literals = v.literals;
            item.has_unit = v.has_unit;
            item.pi_power = v.pi_power;
            item.pi_position = v.pi_position;
            item.arc = v.arc;
        }
        --m_depth;
        return item;
    }

    // [a, b, ...], (a, b, ...), <a, b, ...> after starts_vector(), items of any kind.
    WrittenItem written_list() {
        const Token& open = advance();
        WrittenItem list;
        list.is_list = true;
        list.begin = open.begin;
        TokenKind closer = TokenKind::RightParen;
        std::string closer_text = "')'";
        list.bracket = WrittenBracket::Round;
        if (open.kind == TokenKind::LeftBracket) {
            closer = TokenKind::RightBracket;
            closer_text = "']'";
            list.bracket = WrittenBracket::Square;
        } else if (open.kind == TokenKind::LeftAngle) {
            closer = TokenKind::RightAngle;
            closer_text = open.text == "<" ? "'>'" : open.text == "\u27E8" ? "'\u27E9'" : "'\\rangle'";
            list.bracket = WrittenBracket::Angle;
        }
        // Without commas, white space separates the components (MATLAB); ';' ends a row.
        const ListSeparators separators = list_separators();
        const bool spaces = m_space_separates;
        std::vector<std::vector<WrittenItem>> rows(1);
        for (;;) {
            m_space_separates = !separators.commas;
            rows.back().push_back(written_item());
            m_space_separates = !separators.commas;
            if (separators.commas && accept(TokenKind::Comma)) continue;
            if (accept(TokenKind::Semicolon)) {
                rows.emplace_back();
                continue;
            }
            if (at(closer)) break;
            if (at(TokenKind::End)) fail("expected " + closer_text + " to close the bracket", peek().begin);
            if (!separators.commas && space_before_next()) continue;
            fail("expected ',' or " + closer_text + " after a component", peek().begin);
        }
        m_space_separates = spaces;
        list.end = advance().end;
        const bool one_per_row = std::all_of(rows.begin(), rows.end(), [](const auto& r) { return r.size() == 1; });
        if (rows.size() == 1 || one_per_row) {
            // [1 2 3], [0,707; 0,707; 0; 0]: one list of components.
            for (auto& r : rows) {
                for (auto& i : r) list.items.push_back(std::move(i));
            }
            return list;
        }
        for (auto& r : rows) {
            WrittenItem row;
            row.is_list = true;
            row.bracket = list.bracket;
            row.begin = r.empty() ? list.begin : r.front().begin;
            row.end = r.empty() ? list.end : r.back().end;
            row.items = std::move(r);
            list.items.push_back(std::move(row));
        }
        return list;
    }

    // The {name} after \begin or \end; `position` is set to where the name starts.
    std::string environment_name(const std::string& command, std::size_t& position) {
        if (!accept(TokenKind::LeftBrace)) fail("expected '{' after \\" + command, peek().begin);
        if (!at(TokenKind::Word)) fail("expected the name of a matrix environment, such as bmatrix", peek().begin);
        position = peek().begin;
        const std::string name(advance().text);
        if (!accept(TokenKind::RightBrace)) fail("expected '}' to close the argument of \\" + command, peek().begin);
        return name;
    }

    // \begin{bmatrix} a & b & c \\ d & e & f \end{bmatrix}: entries split by & into
    // columns and by \\ into rows (a \\ before \end is allowed).
    WrittenItem environment() {
        const std::size_t begin = advance().begin;
        std::size_t name_position = 0;
        const std::string name = environment_name("begin", name_position);
        constexpr std::array<std::string_view, 4> known{{"bmatrix", "pmatrix", "Bmatrix", "matrix"}};
        if (std::find(known.begin(), known.end(), name) == known.end()) {
            fail("unknown LaTeX environment '" + name + "': write \\begin{bmatrix} ... \\end{bmatrix}", name_position);
        }
        std::vector<std::vector<WrittenItem>> rows;
        std::vector<WrittenItem> row;
        const std::string end_text = "\\end{" + name + "}";
        const bool spaces = m_space_separates;
        m_space_separates = false;
        while (!at_command("end")) {
            row.push_back(written_item());
            if (accept(TokenKind::Ampersand)) continue;
            if (accept(TokenKind::RowBreak)) {
                rows.push_back(std::move(row));
                row.clear();
                continue;
            }
            if (at_command("end")) break;
            if (at(TokenKind::End)) fail("expected " + end_text + " to close the matrix", peek().begin);
            fail("expected '&', '\\\\' or " + end_text + " after an entry", peek().begin);
        }
        m_space_separates = spaces;
        if (!row.empty()) rows.push_back(std::move(row));
        const std::size_t end_position = advance().begin;
        std::size_t end_name_position = 0;
        if (environment_name("end", end_name_position) != name) fail("expected " + end_text, end_position);
        if (rows.empty()) fail("the matrix has no entries", end_position);

        WrittenItem item;
        item.is_list = true;
        item.bracket = WrittenBracket::Environment;
        item.begin = begin;
        item.end = m_last_end;
        const bool column = std::all_of(rows.begin(), rows.end(), [](const auto& r) { return r.size() == 1; });
        if (rows.size() == 1) {
            item.items = std::move(rows.front());
        } else if (column) {
            for (auto& r : rows) item.items.push_back(std::move(r.front()));
        } else {
            for (auto& r : rows) {
                WrittenItem row_item;
                row_item.is_list = true;
                row_item.bracket = WrittenBracket::Environment;
                row_item.begin = r.front().begin;
                row_item.end = r.back().end;
                row_item.items = std::move(r);
                item.items.push_back(std::move(row_item));
            }
        }
        return item;
    }
};

} // namespace

WrittenAnswer parse_written_answer(std::string_view text) { return AnswerParser(text).written_answer(); }

} // namespace qtutor
