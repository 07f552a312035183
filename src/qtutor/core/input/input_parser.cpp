#include "qtutor/core/input/input_parser.hpp"

#include <string>
#include <vector>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/input/expression_parser.hpp"

namespace qtutor {

namespace {

using namespace detail;

// Numbers, quaternions, vectors and angles, each the whole text.
class ValueParser : public ExpressionParser {
public:
    explicit ValueParser(std::string_view text) : ExpressionParser(text) {}

    Number number() {
        expect_input("a number");
        m_mode = Mode::Number;
        const Value v = sum();
        expect_end("the number");
        return v.parts[0];
    }

    Quaternion quaternion() {
        expect_input("a quaternion such as [1, 2, 3, 4]");
        if (at(TokenKind::LeftBracket)) {
            const Quaternion q = bracket_quaternion();
            expect_end("the quaternion");
            return q;
        }
        if (starts_vector()) fail("write a quaternion in square brackets: [a, x, y, z] or [a, (x, y, z)]", peek().begin);
        m_mode = Mode::Quaternion;
        const Value v = sum();
        expect_end("the quaternion");
        return {v.parts[0], v.parts[1], v.parts[2], v.parts[3]};
    }

    Vec3 vector() {
        expect_input("a vector such as (1, 2, 3)");
        if (!starts_vector()) fail("expected a vector such as (1, 2, 3)", peek().begin);
        const Vec3 v = vector_literal();
        expect_end("the vector");
        return v;
    }

    Angle angle() {
        expect_input("an angle such as 90 or pi/2");
        m_mode = Mode::Angle;
        const Value v = sum();
        std::size_t mark_position = 0;
        const AngleMark mark = angle_mark(mark_position);
        expect_end("the angle");
        return angle_of(v, mark, mark_position);
    }

    Matrix3 matrix() {
        expect_input("a matrix such as [[1, 0, 0], [0, 1, 0], [0, 0, 1]]");
        if (!accept(TokenKind::LeftBracket)) fail("expected a matrix such as [[1, 0, 0], [0, 1, 0], [0, 0, 1]]", peek().begin);
        m_mode = Mode::Number;
        Matrix3 m;
        const bool bracketed_rows = starts_vector();
        for (int row = 0; row < 3; ++row) {
            if (row > 0) {
                const bool separated = bracketed_rows ? accept(TokenKind::Comma) : accept(TokenKind::Semicolon);
                if (!separated) fail(std::string("a matrix has 3 rows; expected ") + (bracketed_rows ? "','" : "';'") + " and the next row", peek().begin);
            }
            Vec3 v;
            if (bracketed_rows) {
                if (!starts_vector()) fail("expected a row such as [1, 0, 0]", peek().begin);
                v = vector_literal();
            } else {
                std::array<Number, 3> entries;
                for (std::size_t col = 0; col < 3; ++col) {
                    if (col > 0 && !accept(TokenKind::Comma)) fail("a row has 3 entries; expected ','", peek().begin);
                    entries[col] = sum().parts[0];
                }
                v = {entries[0], entries[1], entries[2]};
            }
            m.rows[static_cast<std::size_t>(row)] = {v.x, v.y, v.z};
        }
        if (!accept(TokenKind::RightBracket)) fail("expected ']' to close the matrix of 3 rows", peek().begin);
        expect_end("the matrix");
        return m;
    }

private:
    // (x, y, z), <x, y, z>, ⟨x, y, z⟩ or [x, y, z], after starts_vector().
    Vec3 vector_literal() {
        const Token& open = advance();
        TokenKind closer = TokenKind::RightParen;
        std::string closer_text = "')'";
        if (open.kind == TokenKind::LeftBracket) {
            closer = TokenKind::RightBracket;
            closer_text = "']'";
        } else if (open.kind == TokenKind::LeftAngle) {
            closer = TokenKind::RightAngle;
            closer_text = open.text == "<" ? "'>'" : open.text == "\u27E8" ? "'\u27E9'" : "'\\rangle'";
        }
        const Mode saved = m_mode;
        m_mode = Mode::Number;
        std::vector<Number> components;
        std::vector<std::size_t> starts;
        for (;;) {
            starts.push_back(peek().begin);
            components.push_back(sum().parts[0]);
            if (accept(TokenKind::Comma)) continue;
            if (at(closer)) break;
            if (at(TokenKind::End)) fail("expected " + closer_text + " to close the vector", peek().begin);
            fail("expected ',' or " + closer_text + " after a component", peek().begin);
        }
        const std::size_t close_position = advance().begin;
        if (components.size() != 3) {
            fail("a vector has 3 components, found " + std::to_string(components.size()),
                 components.size() > 3 ? starts[3] : close_position);
        }
        m_mode = saved;
        return {components[0], components[1], components[2]};
    }

    // [a, b, c, d] or [a, (x, y, z)] (also with <x, y, z> or [x, y, z]).
    Quaternion bracket_quaternion() {
        advance();
        m_mode = Mode::Number;
        std::vector<Number> components;
        std::vector<std::size_t> starts;
        for (;;) {
            const std::size_t start = peek().begin;
            if (starts_vector()) {
                if (components.size() != 1) fail("a vector part goes right after the real part: [a, (x, y, z)]", start);
                const Vec3 v = vector_literal();
                if (!accept(TokenKind::RightBracket)) fail("expected ']' to close the quaternion", peek().begin);
                return Quaternion::from_parts(components[0], v);
            }
            starts.push_back(start);
            components.push_back(sum().parts[0]);
            if (accept(TokenKind::Comma)) continue;
            if (at(TokenKind::RightBracket)) break;
            if (at(TokenKind::End)) fail("expected ']' to close the quaternion", peek().begin);
            fail("expected ',' or ']' after a component", peek().begin);
        }
        const std::size_t close_position = advance().begin;
        if (components.size() != 4) {
            std::string message = "a quaternion has 4 components, found " + std::to_string(components.size());
            if (components.size() == 2) message += " (or write [a, (x, y, z)])";
            fail(message, components.size() > 4 ? starts[4] : close_position);
        }
        return {components[0], components[1], components[2], components[3]};
    }
};

} // namespace

Number parse_number(std::string_view text) { return ValueParser(text).number(); }

Quaternion parse_quaternion(std::string_view text) { return ValueParser(text).quaternion(); }

Vec3 parse_vector(std::string_view text) { return ValueParser(text).vector(); }

Angle parse_angle(std::string_view text) { return ValueParser(text).angle(); }

Matrix3 parse_matrix(std::string_view text) { return ValueParser(text).matrix(); }

std::vector<Quaternion> parse_units(std::string_view text) {
    const auto fail = [&](const std::string& message, std::size_t at) {
        throw InputError(message, std::string(text), at);
    };
    const auto starts = [&](std::size_t at, std::string_view what) { return text.substr(at).starts_with(what); };
    const auto skip_separators = [&](std::size_t at) {
        for (;;) {
            if (at < text.size() && (text[at] == ' ' || text[at] == '\t' || text[at] == '*')) {
                ++at;
            } else if (starts(at, "\u00B7")) {
                at += 2;
            } else {
                return at;
            }
        }
    };
    std::vector<Quaternion> factors;
    std::size_t at = skip_separators(0);
    if (at == text.size()) fail("expected a product of units such as \"i j k\"", at);
    while (at < text.size()) {
        const std::size_t begin = at;
        const bool paren = text[at] == '(';
        if (paren) at = skip_separators(at + 1);
        int sign = 1;
        if (at < text.size() && (text[at] == '-' || text[at] == '+')) {
            sign = text[at] == '-' ? -1 : 1;
            ++at;
        } else if (starts(at, "\u2212")) {
            sign = -1;
            at += 3;
        }
        if (at < text.size() && text[at] == ' ') at = skip_separators(at);
        if (at >= text.size()) fail("expected a unit 1, i, j or k", at);
        Quaternion unit;
        switch (text[at]) {
        case '1': unit = {Number(sign), Number(0), Number(0), Number(0)}; break;
        case 'i': unit = {Number(0), Number(sign), Number(0), Number(0)}; break;
        case 'j': unit = {Number(0), Number(0), Number(sign), Number(0)}; break;
        case 'k': unit = {Number(0), Number(0), Number(0), Number(sign)}; break;
        default: fail("expected a unit 1, i, j or k", at);
        }
        ++at;
        if (text[at - 1] != '1' && starts(at, "\u20D7")) at += 3; // i⃗: the arrow of the chapter's notation
        if (paren) {
            at = skip_separators(at);
            if (at >= text.size() || text[at] != ')') fail("expected ')' after the unit", at);
            ++at;
        }
        if (factors.size() == max_unit_factors) {
            fail("at most " + std::to_string(max_unit_factors) + " units in a product", begin);
        }
        factors.push_back(unit);
        at = skip_separators(at);
    }
    return factors;
}

} // namespace qtutor
