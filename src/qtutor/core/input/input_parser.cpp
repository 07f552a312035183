#include "qtutor/core/input/input_parser.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>
#include <string>
#include <vector>

#include "qtutor/core/base/checked_int.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/input/input_lexer.hpp"

namespace qtutor {

namespace {

// Grammar (a recursive-descent parser over the tokens of input_lexer):
//   sum      := term (('+' | '-') term)*
//   term     := chain [unit (('*' | '/') juxt)*]    units only in a + bi + cj + dk
//   chain    := juxt (('*' | '/') juxt)*
//   juxt     := factor implicit*                    implicit: a factor that starts with
//                                                   √ sqrt π pi ( { \frac, never a digit
//   factor   := ('+' | '-') factor | primary
//   primary  := NUMBER | '(' sum ')' | '{' sum '}' | root factor | π | \frac{sum}{sum} | unit
// A unit after a whole chain scales the chain (√2/2 i is (√2/2)·i), while side-by-side
// factors bind tighter than * and / (1/2√3 is 1/(2√3)), as textbooks write them.

constexpr std::string_view too_large = "number too large for exact arithmetic";
constexpr int max_depth = 200; // nested parentheses, roots and signs

// What a (sub)expression may contain.
enum class Mode {
    Number,     // exact numbers only
    Quaternion, // numbers and the units i, j, k
    Angle,      // numbers and π
    Answer,     // numbers, i, j, k and π: what a student may write (parse_written_answer)
};

// A partial result: w + x i + y j + z k (only w outside quaternion and answer mode),
// times π^pi_power (only in angle and answer mode).
struct Value {
    std::array<Exact, 4> parts{};
    bool has_unit = false;
    int pi_power = 0;
    std::size_t pi_position = 0; // where π first appeared, for errors about it
    // What answer checking needs to know of how each part was written: how many
    // terms wrote it, and its digits when that was one number literal (0.707, 0.707i).
    std::array<int, 4> terms{};
    std::array<std::optional<LiteralDigits>, 4> literals{};
    bool bare_unit = false; // just i, j or k, so a factor next to it is that part's coefficient

    bool is_zero() const {
        return std::all_of(parts.begin(), parts.end(), [](const Exact& p) { return p.is_zero(); });
    }
};

Value negate(Value v) {
    for (auto& p : v.parts) p = -p;
    v.bare_unit = false;
    return v;
}

// The parts a value writes, once each, with no literal digits: the result of an
// operation other than a sign, which no longer shows the digits of its operands.
void forget_digits(Value& v) {
    for (std::size_t i = 0; i < 4; ++i) {
        if (v.terms[i] > 0) v.terms[i] = 1;
        v.literals[i].reset();
    }
    v.bare_unit = false;
}

// The digits of a number literal as written: 0.0500 has 3 significant figures and 4 places.
LiteralDigits digits_of(std::string_view text) {
    LiteralDigits d;
    const std::size_t dot = text.find('.');
    d.decimal = dot != std::string_view::npos;
    d.decimal_places = d.decimal ? static_cast<int>(text.size() - dot - 1) : 0;
    bool leading = true;
    for (const char c : text) {
        if (c == '.') continue;
        if (leading && c == '0') continue;
        leading = false;
        ++d.significant_figures;
    }
    return d;
}

bool equals_ignoring_case(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

bool is_word(const Token& t, std::string_view word) { return t.kind == TokenKind::Word && equals_ignoring_case(t.text, word); }

bool is_any_word(const Token& t, std::initializer_list<std::string_view> words) {
    return std::any_of(words.begin(), words.end(), [&](std::string_view w) { return is_word(t, w); });
}

// 1, 2, 3 for the unit words i, j, k (lower case only: I could be an identity); else nothing.
std::optional<std::size_t> unit_index(const Token& t) {
    if (t.kind != TokenKind::Word || t.text.size() != 1) return std::nullopt;
    switch (t.text[0]) {
    case 'i': return 1;
    case 'j': return 2;
    case 'k': return 3;
    default: return std::nullopt;
    }
}

bool is_opener(TokenKind k) {
    return k == TokenKind::LeftParen || k == TokenKind::LeftBracket || k == TokenKind::LeftBrace || k == TokenKind::LeftAngle;
}

bool is_closer(TokenKind k) {
    return k == TokenKind::RightParen || k == TokenKind::RightBracket || k == TokenKind::RightBrace ||
           k == TokenKind::RightAngle;
}

class Parser {
public:
    explicit Parser(std::string_view text) : m_text(text), m_tokens(tokenize(text)) {}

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
        enum class Unit { None, Degrees, Radians };
        Unit unit = Unit::None;
        const Token& marker = peek();
        if (marker.kind == TokenKind::Degree || is_any_word(marker, {"deg", "degree", "degrees"})) {
            unit = Unit::Degrees;
            advance();
        } else if (is_any_word(marker, {"rad", "radian", "radians"})) {
            unit = Unit::Radians;
            advance();
        }
        expect_end("the angle");

        const Exact& x = v.parts[0];
        if (x.is_zero()) return Angle::from_degrees(Number(0));
        if (v.pi_power == 0) {
            if (unit == Unit::Radians) return Angle::from_radians(x.to_double());
            // Angle is exact only for rational degrees; √2° is kept as a decimal.
            if (x.is_rational()) return Angle::from_degrees(Number(x));
            return Angle::from_degrees(Number::approximate(x.to_double()));
        }
        if (v.pi_power != 1) fail("an angle must be a number of degrees or a multiple of π", v.pi_position);
        if (unit == Unit::Degrees) fail("an angle written with π is in radians, not degrees", marker.begin);
        if (!x.is_rational()) return Angle::from_degrees(Number::approximate(x.to_double() * 180.0));
        std::optional<Angle> angle;
        guarded(v.pi_position, [&] { angle = Angle::from_pi_radians(x.rational()); });
        return *angle;
    }

    WrittenAnswer written_answer() {
        expect_input("an answer");
        m_mode = Mode::Answer;
        WrittenAnswer answer;
        answer.item = written_item();
        const Token& marker = peek();
        if (marker.kind == TokenKind::Degree || is_any_word(marker, {"deg", "degree", "degrees"})) {
            answer.unit = WrittenAngleUnit::Degrees;
        } else if (is_any_word(marker, {"rad", "radian", "radians"})) {
            answer.unit = WrittenAngleUnit::Radians;
        }
        if (answer.unit != WrittenAngleUnit::None) {
            answer.unit_position = marker.begin;
            advance();
        }
        expect_end("the answer");
        return answer;
    }

private:
    // ---- tokens ----

    const Token& peek(std::size_t ahead = 0) const { return m_tokens[std::min(m_index + ahead, m_tokens.size() - 1)]; }
    bool at(TokenKind kind) const { return peek().kind == kind; }

    const Token& advance() {
        const Token& t = m_tokens[m_index];
        if (t.kind != TokenKind::End) {
            ++m_index;
            m_last_end = t.end;
        }
        return t;
    }

    bool accept(TokenKind kind) {
        if (!at(kind)) return false;
        advance();
        return true;
    }

    [[noreturn]] void fail(const std::string& message, std::size_t position) const {
        throw InputError(message, std::string(m_text), position);
    }

    // Runs exact arithmetic, turning its errors into InputErrors at `position`.
    template <typename F>
    void guarded(std::size_t position, F&& compute) const {
        try {
            compute();
        } catch (const OverflowError&) {
            fail(std::string(too_large), position);
        } catch (const MathError& e) {
            fail(e.what(), position);
        }
    }

    void expect_input(const std::string& what) const {
        if (at(TokenKind::End)) fail("empty input: expected " + what, peek().begin);
    }

    void expect_end(const std::string& what) const {
        if (!at(TokenKind::End)) fail("unexpected text after " + what, peek().begin);
    }

    // "expected a number", naming what was found instead.
    [[noreturn]] void expected_number() const {
        const Token& t = peek();
        if (t.kind == TokenKind::End) fail("expected a number", t.begin);
        fail("expected a number, found '" + std::string(m_text.substr(t.begin, t.end - t.begin)) + "'", t.begin);
    }

    bool units_allowed() const { return m_mode == Mode::Quaternion || m_mode == Mode::Answer; }

    bool starts_unit() const {
        const Token& t = peek();
        return unit_index(t).has_value() ||
               (t.kind == TokenKind::Command && (t.text == "vec" || t.text == "mathbf"));
    }

    bool starts_root() const { return at(TokenKind::Root) || is_word(peek(), "sqrt"); }
    bool starts_pi() const { return at(TokenKind::Pi) || is_word(peek(), "pi"); }
    bool starts_fraction() const {
        const Token& t = peek();
        return t.kind == TokenKind::Command && (t.text == "frac" || t.text == "dfrac" || t.text == "tfrac");
    }

    // A factor that multiplies the one before it without an operator (2√3, 2π, 3(1 + √2)).
    // Never a number literal, so that "2 3" is a typo and not 6.
    bool starts_implicit_factor() const {
        return starts_root() || starts_pi() || starts_fraction() || at(TokenKind::LeftParen) || at(TokenKind::LeftBrace);
    }

    // A vector literal starts here: < ⟨ [ always, ( when a comma follows inside it.
    bool starts_vector() const {
        const TokenKind first = peek().kind;
        if (first == TokenKind::LeftAngle || first == TokenKind::LeftBracket) return true;
        if (first != TokenKind::LeftParen) return false;
        int depth = 0;
        for (std::size_t i = m_index; i < m_tokens.size(); ++i) {
            const TokenKind k = m_tokens[i].kind;
            if (is_opener(k)) {
                ++depth;
            } else if (is_closer(k)) {
                if (--depth == 0) return false;
            } else if (k == TokenKind::Comma && depth == 1) {
                return true;
            }
        }
        return false;
    }

    // ---- written answers ----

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
        for (;;) {
            list.items.push_back(written_item());
            if (accept(TokenKind::Comma)) continue;
            if (at(closer)) break;
            if (at(TokenKind::End)) fail("expected " + closer_text + " to close the bracket", peek().begin);
            fail("expected ',' or " + closer_text + " after a component", peek().begin);
        }
        list.end = advance().end;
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

    // ---- arithmetic on partial results ----

    Value add(Value a, const Value& b, std::size_t position) const {
        if (a.pi_power != b.pi_power && !a.is_zero() && !b.is_zero()) {
            fail("cannot add a multiple of π and a plain number", position);
        }
        if (a.is_zero()) {
            a.pi_power = b.pi_power;
            a.pi_position = b.pi_position;
        }
        guarded(position, [&] {
            for (std::size_t i = 0; i < 4; ++i) a.parts[i] += b.parts[i];
        });
        for (std::size_t i = 0; i < 4; ++i) {
            const int terms = a.terms[i] + b.terms[i];
            a.literals[i] = terms == 1 ? (a.terms[i] == 1 ? a.literals[i] : b.literals[i]) : std::nullopt;
            a.terms[i] = terms;
        }
        a.has_unit = a.has_unit || b.has_unit;
        a.bare_unit = false;
        return a;
    }

    Value multiply(const Value& a, const Value& b, std::size_t position) const {
        if (a.has_unit && b.has_unit) fail("i, j and k can only be multiplied by numbers", position);
        const Exact& scale = a.has_unit ? b.parts[0] : a.parts[0];
        Value result = a.has_unit ? a : b;
        guarded(position, [&] {
            for (auto& p : result.parts) p *= scale;
        });
        result.pi_power = a.pi_power + b.pi_power;
        result.pi_position = a.pi_power != 0 ? a.pi_position : b.pi_position;
        // 0.707 i: the literal is the coefficient of the unit, and keeps its digits.
        const bool coefficient_of_unit = a.bare_unit != b.bare_unit && !(a.has_unit && b.has_unit);
        const std::optional<LiteralDigits> coefficient_digits = a.bare_unit ? b.literals[0] : a.literals[0];
        forget_digits(result);
        if (coefficient_of_unit) {
            for (std::size_t i = 1; i < 4; ++i) {
                if (result.terms[i] > 0) result.literals[i] = coefficient_digits;
            }
        }
        return result;
    }

    Value divide(Value a, const Value& b, std::size_t position) const {
        if (b.has_unit) fail("cannot divide by i, j or k", position);
        if (b.parts[0].is_zero()) fail("division by zero", position);
        guarded(position, [&] {
            for (auto& p : a.parts) p /= b.parts[0];
        });
        if (a.pi_power == 0) a.pi_position = b.pi_position;
        a.pi_power -= b.pi_power;
        forget_digits(a);
        return a;
    }

    // ---- grammar ----

    Value sum() {
        Value value = term();
        while (at(TokenKind::Plus) || at(TokenKind::Minus)) {
            const Token& op = advance();
            const bool minus = op.kind == TokenKind::Minus;
            const Value right = term();
            value = add(value, minus ? negate(right) : right, op.begin);
        }
        return value;
    }

    Value term() {
        Value value = chain();
        if (units_allowed() && starts_unit()) {
            const std::size_t position = peek().begin;
            value = multiply(value, unit(), position);
            while (at(TokenKind::Times) || at(TokenKind::Divide)) value = apply_operator(value);
        }
        return value;
    }

    Value chain() {
        Value value = juxtaposition();
        while (at(TokenKind::Times) || at(TokenKind::Divide)) value = apply_operator(value);
        return value;
    }

    Value apply_operator(const Value& left) {
        const Token& op = advance();
        const bool times = op.kind == TokenKind::Times;
        const std::size_t position = op.begin;
        const Value right = juxtaposition();
        return times ? multiply(left, right, position) : divide(left, right, position);
    }

    Value juxtaposition() {
        Value value = factor();
        while (starts_implicit_factor()) {
            const std::size_t position = peek().begin;
            value = multiply(value, factor(), position);
        }
        return value;
    }

    // Every cycle of the recursion passes through here, so this is where depth is bounded:
    // a command-line argument of 100 000 '(' must give an error, not overflow the stack.
    Value factor() {
        if (m_depth >= max_depth) fail("the expression is nested too deeply", peek().begin);
        ++m_depth;
        Value v;
        if (at(TokenKind::Minus)) {
            advance();
            v = negate(factor());
        } else if (accept(TokenKind::Plus)) {
            v = factor();
        } else {
            v = primary();
        }
        --m_depth;
        return v;
    }

    Value primary() {
        const Token& t = peek();
        if (t.kind == TokenKind::Number) return literal();
        if (t.kind == TokenKind::LeftParen) return group(TokenKind::RightParen, "expected ')' to close the parenthesis");
        if (t.kind == TokenKind::LeftBrace) return group(TokenKind::RightBrace, "expected '}' to close the brace");
        if (starts_root()) return root();
        if (starts_pi()) return pi();
        if (starts_fraction()) return fraction();
        if (units_allowed() && starts_unit()) return unit();
        expected_number();
    }

    Value literal() {
        const Token& t = advance();
        const std::string_view text = t.text;
        const std::size_t dot = text.find('.');
        const std::string_view whole = text.substr(0, dot);
        std::string_view decimals = dot == std::string_view::npos ? std::string_view() : text.substr(dot + 1);
        while (!decimals.empty() && decimals.back() == '0') decimals.remove_suffix(1);
        Value v;
        // Decimals are exact: 1.15 = 115/100 = 23/20.
        guarded(t.begin, [&] {
            std::int64_t numerator = 0;
            std::int64_t denominator = 1;
            for (const char c : whole) numerator = checked_add(checked_mul(numerator, 10), c - '0');
            for (const char c : decimals) {
                numerator = checked_add(checked_mul(numerator, 10), c - '0');
                denominator = checked_mul(denominator, 10);
            }
            v.parts[0] = Rational(numerator, denominator);
        });
        v.terms[0] = 1;
        v.literals[0] = digits_of(text);
        return v;
    }

    Value group(TokenKind closer, const char* missing) {
        advance();
        const Value v = sum();
        if (!accept(closer)) fail(missing, peek().begin);
        return v;
    }

    Value root() {
        const std::size_t position = advance().begin;
        // A signed radicand (√−2) is read so that the error can say what is wrong with it.
        const Value radicand = factor();
        if (radicand.has_unit) fail("sqrt of i, j or k is not supported", position);
        if (radicand.pi_power != 0) fail("sqrt of π is not supported", position);
        Value v;
        guarded(position, [&] {
            const Exact& x = radicand.parts[0];
            if (!x.is_rational()) fail("nested roots are not supported", position);
            if (x.sign() < 0) fail("sqrt of a negative number", position);
            v.parts[0] = Exact::sqrt_of(x.rational());
        });
        v.terms[0] = 1;
        return v;
    }

    Value pi() {
        const std::size_t position = advance().begin;
        if (m_mode != Mode::Angle && m_mode != Mode::Answer) fail("π is only allowed in an angle", position);
        Value v;
        v.parts[0] = Exact(1);
        v.terms[0] = 1;
        v.pi_power = 1;
        v.pi_position = position;
        return v;
    }

    // \frac{numerator}{denominator}
    Value fraction() {
        const Token& command = advance();
        const std::size_t position = command.begin;
        const std::string name(command.text);
        const auto argument = [&] {
            if (!accept(TokenKind::LeftBrace)) fail("expected '{' after \\" + name, peek().begin);
            const Value v = sum();
            if (!accept(TokenKind::RightBrace)) fail("expected '}' to close the argument of \\" + name, peek().begin);
            return v;
        };
        const Value numerator = argument();
        const Value denominator = argument();
        return divide(numerator, denominator, position);
    }

    // i, j, k or \vec{i}, \mathbf{i}; each at most once in a quaternion.
    Value unit() {
        const Token& first = advance();
        const std::size_t position = first.begin;
        std::optional<std::size_t> index = unit_index(first);
        if (first.kind == TokenKind::Command) {
            const std::string name(first.text);
            if (!accept(TokenKind::LeftBrace)) fail("expected '{' after \\" + name, peek().begin);
            index = unit_index(peek());
            if (!index) fail("expected i, j or k in \\" + name + "{...}", peek().begin);
            advance();
            if (!accept(TokenKind::RightBrace)) fail("expected '}' to close the argument of \\" + name, peek().begin);
        }
        const std::string letter(1, "?ijk"[*index]);
        const unsigned bit = 1U << *index;
        if ((m_seen_units & bit) != 0) fail("the unit " + letter + " appears more than once", position);
        m_seen_units |= bit;
        Value v;
        v.parts[*index] = Exact(1);
        v.has_unit = true;
        v.terms[*index] = 1;
        v.bare_unit = true;
        return v;
    }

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
        std::vector<Exact> components;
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
        std::vector<Exact> components;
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

    std::string_view m_text;
    std::vector<Token> m_tokens;
    std::size_t m_index = 0;
    Mode m_mode = Mode::Number;
    int m_depth = 0;           // factors being read, one inside the other
    std::size_t m_last_end = 0; // where the last token read ends
    unsigned m_seen_units = 0; // bit n set once unit n (1 = i, 2 = j, 3 = k) was read
};

} // namespace

Number parse_number(std::string_view text) { return Parser(text).number(); }

Quaternion parse_quaternion(std::string_view text) { return Parser(text).quaternion(); }

Vec3 parse_vector(std::string_view text) { return Parser(text).vector(); }

Angle parse_angle(std::string_view text) { return Parser(text).angle(); }

WrittenAnswer parse_written_answer(std::string_view text) { return Parser(text).written_answer(); }

} // namespace qtutor
