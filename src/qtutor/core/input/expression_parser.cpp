#include "qtutor/core/input/expression_parser.hpp"

#include <cctype>


namespace qtutor::detail {

namespace {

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

} // namespace

bool is_word(const Token& t, std::string_view word) { return t.kind == TokenKind::Word && equals_ignoring_case(t.text, word); }

bool is_any_word(const Token& t, std::initializer_list<std::string_view> words) {
    return std::any_of(words.begin(), words.end(), [&](std::string_view w) { return is_word(t, w); });
}

ExpressionParser::ExpressionParser(std::string_view text) : m_text(text), m_tokens(tokenize(text)) {}

const Token& ExpressionParser::advance() {
    const Token& t = m_tokens[m_index];
    if (t.kind != TokenKind::End) {
        ++m_index;
        m_last_end = t.end;
    }
    return t;
}

bool ExpressionParser::accept(TokenKind kind) {
    if (!at(kind)) return false;
    advance();
    return true;
}

void ExpressionParser::fail(const std::string& message, std::size_t position) const {
    throw InputError(message, std::string(m_text), position);
}

void ExpressionParser::expect_input(const std::string& what) const {
    if (at(TokenKind::End)) fail("empty input: expected " + what, peek().begin);
}

void ExpressionParser::expect_end(const std::string& what) const {
    if (!at(TokenKind::End)) fail("unexpected text after " + what, peek().begin);
}

// A vector literal starts here: < ⟨ [ always, ( when a comma follows inside it.
bool ExpressionParser::starts_vector() const {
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

// "expected a number", naming what was found instead.
void ExpressionParser::expected_number() const {
    const Token& t = peek();
    if (t.kind == TokenKind::End) fail("expected a number", t.begin);
    fail("expected a number, found '" + std::string(m_text.substr(t.begin, t.end - t.begin)) + "'", t.begin);
}

bool ExpressionParser::starts_unit() const {
    const Token& t = peek();
    return unit_index(t).has_value() ||
           (t.kind == TokenKind::Command && (t.text == "vec" || t.text == "mathbf"));
}

bool ExpressionParser::starts_fraction() const {
    const Token& t = peek();
    return t.kind == TokenKind::Command && (t.text == "frac" || t.text == "dfrac" || t.text == "tfrac");
}

// A factor that multiplies the one before it without an operator (2√3, 2π, 3(1 + √2)).
// Never a number literal, so that "2 3" is a typo and not 6.
bool ExpressionParser::starts_implicit_factor() const {
    return starts_root() || starts_pi() || starts_fraction() || at(TokenKind::LeftParen) || at(TokenKind::LeftBrace);
}

Value ExpressionParser::add(Value a, const Value& b, std::size_t position) const {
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

Value ExpressionParser::multiply(const Value& a, const Value& b, std::size_t position) const {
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

Value ExpressionParser::divide(Value a, const Value& b, std::size_t position) const {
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

Value ExpressionParser::sum() {
    Value value = term();
    while (at(TokenKind::Plus) || at(TokenKind::Minus)) {
        const Token& op = advance();
        const bool minus = op.kind == TokenKind::Minus;
        const Value right = term();
        value = add(value, minus ? negate(right) : right, op.begin);
    }
    return value;
}

Value ExpressionParser::term() {
    Value value = chain();
    if (units_allowed() && starts_unit()) {
        const std::size_t position = peek().begin;
        value = multiply(value, unit(), position);
        while (at(TokenKind::Times) || at(TokenKind::Divide)) value = apply_operator(value);
    }
    return value;
}

Value ExpressionParser::chain() {
    Value value = juxtaposition();
    while (at(TokenKind::Times) || at(TokenKind::Divide)) value = apply_operator(value);
    return value;
}

// A product without operator binds tighter than / (1/2√3 = 1/(2√3)), except that
// a factor with i, j or k, which cannot be divided by, ends the divisor and
// multiplies the quotient: 1/12(1 − i − j + k) = (1/12)(1 − i − j + k), as
// textbooks mean it. 1/(2i) still cannot be read.
Value ExpressionParser::apply_operator(const Value& left) {
    const Token& op = advance();
    const std::size_t position = op.begin;
    if (op.kind == TokenKind::Times) return multiply(left, juxtaposition(), position);
    Value divisor = factor();
    while (starts_implicit_factor()) {
        const std::size_t at = peek().begin;
        Value next = factor();
        if (next.has_unit && !divisor.has_unit) {
            Value quotient = multiply(divide(left, divisor, position), next, at);
            while (starts_implicit_factor()) {
                const std::size_t further = peek().begin;
                quotient = multiply(quotient, factor(), further);
            }
            return quotient;
        }
        divisor = multiply(divisor, next, at);
    }
    return divide(left, divisor, position);
}

Value ExpressionParser::juxtaposition() {
    Value value = factor();
    while (starts_implicit_factor()) {
        const std::size_t position = peek().begin;
        value = multiply(value, factor(), position);
    }
    return value;
}

// Every cycle of the recursion passes through here, so this is where depth is bounded:
// a command-line argument of 100 000 '(' must give an error, not overflow the stack.
Value ExpressionParser::factor() {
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

Value ExpressionParser::primary() {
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

Value ExpressionParser::literal() {
    const Token& t = advance();
    const std::string_view text = t.text;
    const std::size_t dot = text.find('.');
    const std::string_view whole = text.substr(0, dot);
    std::string_view decimals = dot == std::string_view::npos ? std::string_view() : text.substr(dot + 1);
    while (!decimals.empty() && decimals.back() == '0') decimals.remove_suffix(1);
    Value v;
    // Decimals are exact: 1.15 = 115/100 = 23/20.
    guarded(t.begin, [&] {
        std::string digits(whole);
        digits += decimals;
        v.parts[0] = Rational(Integer::from_decimal(digits), Integer::power_of_ten(static_cast<int>(decimals.size())));
    });
    v.terms[0] = 1;
    v.literals[0] = digits_of(text);
    return v;
}

Value ExpressionParser::group(TokenKind closer, const char* missing) {
    advance();
    const Value v = sum();
    if (!accept(closer)) fail(missing, peek().begin);
    return v;
}

Value ExpressionParser::root() {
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

Value ExpressionParser::pi() {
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
Value ExpressionParser::fraction() {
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
Value ExpressionParser::unit() {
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

} // namespace qtutor::detail
