#include "qtutor/core/input/input_parser.hpp"

#include <string>
#include <vector>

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

} // namespace qtutor
