#include "qtutor/core/input/expression_parser.hpp"

#include <cctype>
#include <cmath>
#include <numbers>

#include "qtutor/core/math/trig.hpp"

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

// The functions of answers, by their token (a word, or a LaTeX command: \cos).
enum class Function { None, Cos, Sin, Tan, Acos, Asin, Atan, Exp, E };

Function function_of(const Token& t) {
    if (t.kind != TokenKind::Word && t.kind != TokenKind::Command) return Function::None;
    if (is_word(t, "cos") || (t.kind == TokenKind::Command && t.text == "cos")) return Function::Cos;
    if (is_word(t, "sin") || (t.kind == TokenKind::Command && t.text == "sin")) return Function::Sin;
    if (is_word(t, "tan") || (t.kind == TokenKind::Command && t.text == "tan")) return Function::Tan;
    const Token word{TokenKind::Word, t.begin, t.end, t.text};
    if (is_any_word(word, {"acos", "arccos"})) return Function::Acos;
    if (is_any_word(word, {"asin", "arcsin"})) return Function::Asin;
    if (is_any_word(word, {"atan", "arctan"})) return Function::Atan;
    if (is_word(word, "exp")) return Function::Exp;
    if (t.kind == TokenKind::Word && t.text == "e") return Function::E;
    return Function::None;
}

// A number literal that can be half of a decimal comma: digits only.
bool plain_digits(const Token& t) { return t.kind == TokenKind::Number && t.text.find('.') == std::string_view::npos; }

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
        } else if (m_mode == Mode::Answer && depth == 1 && i > m_index + 1) {
            // (1,5; 2; 0,25) and (1 2 3), (1 -2 3): a ';', or a number after white space
            // that follows a whole operand, makes a list.
            if (k == TokenKind::Semicolon) return true;
            const Token& before = m_tokens[i - 1];
            const Token& t = m_tokens[i];
            const bool after_space = t.begin > before.end;
            const bool before_ends = before.kind == TokenKind::Number || is_closer(before.kind) ||
                                     before.kind == TokenKind::Pi || before.kind == TokenKind::Degree;
            const bool signed_number = (k == TokenKind::Minus || k == TokenKind::Plus) && i + 1 < m_tokens.size() &&
                                       m_tokens[i + 1].begin == t.end && m_tokens[i + 1].kind == TokenKind::Number;
            if (after_space && before_ends && (k == TokenKind::Number || signed_number)) return true;
        }
    }
    return false;
}

ExpressionParser::ListSeparators ExpressionParser::list_separators() {
    ListSeparators found;
    std::vector<std::size_t> commas;
    std::vector<std::size_t> row_sizes{1};
    int depth = 1;
    std::size_t i = m_index;
    for (; i < m_tokens.size() && depth > 0; ++i) {
        const TokenKind k = m_tokens[i].kind;
        if (k == TokenKind::End) break;
        if (is_opener(k)) ++depth;
        if (is_closer(k)) --depth;
        if (depth != 1) continue;
        if (k == TokenKind::Comma) {
            commas.push_back(i);
            ++row_sizes.back();
        } else if (k == TokenKind::Semicolon) {
            found.semicolons = true;
            row_sizes.push_back(1);
        }
    }
    found.commas = !commas.empty();
    if (!found.semicolons || !found.commas) return found;
    const bool matrix = row_sizes.size() == 3 && std::all_of(row_sizes.begin(), row_sizes.end(), [](std::size_t n) { return n == 3; });
    if (matrix) return found;
    // Decimal commas: every ',' sits between digits, with no space on either side.
    for (const std::size_t c : commas) {
        const Token& comma = m_tokens[c];
        if (c == 0 || c + 1 >= m_tokens.size() || !plain_digits(m_tokens[c - 1]) || !plain_digits(m_tokens[c + 1]) ||
            m_tokens[c - 1].end != comma.begin || m_tokens[c + 1].begin != comma.end) {
            fail("with ';' between the components, ',' is a decimal comma, as in 0,707", comma.begin);
        }
    }
    for (auto c = commas.rbegin(); c != commas.rend(); ++c) {
        Token& whole = m_tokens[*c - 1];
        const Token& decimals = m_tokens[*c + 1];
        m_merged.push_back(std::string(whole.text) + "." + std::string(decimals.text));
        whole.end = decimals.end;
        whole.text = m_merged.back();
        m_tokens.erase(m_tokens.begin() + static_cast<std::ptrdiff_t>(*c), m_tokens.begin() + static_cast<std::ptrdiff_t>(*c + 2));
    }
    found.commas = false;
    return found;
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
    if (space_before_next()) return false; // [2 √3] is two components
    return starts_root() || starts_pi() || starts_fraction() || at(TokenKind::LeftParen) || at(TokenKind::LeftBrace) ||
           starts_function();
}

bool ExpressionParser::starts_function() const {
    if (m_mode != Mode::Answer) return false;
    const Function f = function_of(peek());
    return f != Function::None && (f != Function::E || peek(1).kind == TokenKind::Power);
}

// MATLAB's rule: in [1 -2 3] a sign after white space and right before its operand starts
// a component; [1 - 2 3] and [1-2 3] subtract.
bool ExpressionParser::sign_starts_component() const {
    return space_before_next() && peek(1).begin == peek().end;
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
    a.arc = a.arc || b.arc;
    return a;
}

Value ExpressionParser::multiply(const Value& a, const Value& b, std::size_t position) const {
    if (a.has_unit && b.has_unit) fail("i, j and k can only be multiplied by numbers", position);
    const Number scale = a.has_unit ? b.parts[0] : a.parts[0];
    Value result = a.has_unit ? a : b;
    guarded(position, [&] {
        for (auto& p : result.parts) p *= scale;
    });
    result.pi_power = a.pi_power + b.pi_power;
    result.pi_position = a.pi_power != 0 ? a.pi_position : b.pi_position;
    result.arc = a.arc || b.arc;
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
    a.arc = a.arc || b.arc;
    forget_digits(a);
    return a;
}

Value ExpressionParser::sum() {
    Value value = term();
    while ((at(TokenKind::Plus) || at(TokenKind::Minus)) && !sign_starts_component()) {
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
        if (at(TokenKind::Power)) v = power(v);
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
    if (starts_function()) return function();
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
    const bool spaces = m_space_separates;
    m_space_separates = false; // (1 - 2) and (1 -2) are one number inside a list too
    const Value v = sum();
    m_space_separates = spaces;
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
    v.parts[0] = root_of(radicand.parts[0], position);
    v.terms[0] = 1;
    return v;
}

// √x: exact for a rational x and, in answers, for a nested root that denests; otherwise,
// in answers, a decimal approximation.
Number ExpressionParser::root_of(const Number& x, std::size_t position) const {
    Number result;
    guarded(position, [&] {
        if (x.is_exact() && !x.exact().is_rational()) {
            if (m_mode != Mode::Answer) fail("nested roots are not supported", position);
            if (x.sign() < 0) fail("sqrt of a negative number", position);
            const std::optional<Exact> denested = denested_sqrt(x.exact());
            result = denested ? Number(*denested) : Number::approximate(std::sqrt(x.to_double()));
            return;
        }
        if (x.sign() < 0) fail("sqrt of a negative number", position);
        result = x.sqrt();
    });
    return result;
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

AngleMark ExpressionParser::angle_mark(std::size_t& position) {
    const Token& marker = peek();
    AngleMark mark = AngleMark::None;
    if (marker.kind == TokenKind::Degree || is_any_word(marker, {"deg", "degree", "degrees"})) {
        mark = AngleMark::Degrees;
    } else if (is_any_word(marker, {"rad", "radian", "radians"})) {
        mark = AngleMark::Radians;
    }
    if (mark != AngleMark::None) {
        position = marker.begin;
        advance();
    }
    return mark;
}

Angle ExpressionParser::angle_of(const Value& v, AngleMark mark, std::size_t mark_position) const {
    const Number& x = v.parts[0];
    if (x.is_zero()) return Angle::from_degrees(Number(0));
    const bool rational = x.is_exact() && x.exact().is_rational();
    if (v.pi_power == 0) {
        if (mark == AngleMark::Radians) return Angle::from_radians(x.to_double());
        // Angle is exact only for rational degrees; √2° is kept as a decimal.
        if (rational) return Angle::from_degrees(x);
        return Angle::from_degrees(Number::approximate(x.to_double()));
    }
    if (v.pi_power != 1) fail("an angle must be a number of degrees or a multiple of \u03C0", v.pi_position);
    if (mark == AngleMark::Degrees) fail("an angle written with \u03C0 is in radians, not degrees", mark_position);
    if (!rational) return Angle::from_degrees(Number::approximate(x.to_double() * 180.0));
    std::optional<Angle> angle;
    guarded(v.pi_position, [&] { angle = Angle::from_pi_radians(x.exact().rational()); });
    return *angle;
}

// base ^ exponent, for a rational exponent: exact for an exact base and a whole or half
// exponent (3^2, 2^(-1/2) = √2/2), a decimal otherwise.
Value ExpressionParser::power(const Value& base) {
    const std::size_t position = advance().begin;
    if (m_mode != Mode::Answer) fail("powers (^) are not supported", position);
    const std::size_t exponent_position = peek().begin;
    const Value e = factor();
    const Number& n = e.parts[0];
    if (e.has_unit || e.pi_power != 0 || !n.is_exact() || !n.exact().is_rational()) {
        fail("only a rational exponent is supported, such as 2, -1 or 1/2", exponent_position);
    }
    if (base.has_unit) fail("powers of i, j and k are not supported", position);
    const Rational r = n.exact().rational();
    const std::optional<std::int64_t> p = r.num().to_int64();
    const std::optional<std::int64_t> q = r.den().to_int64();
    constexpr std::int64_t max_exponent = 64;
    if (!p || !q || *p > max_exponent || *p < -max_exponent || *q > max_exponent) {
        fail("the exponent is too large (at most 64, and halves to 1/64)", exponent_position);
    }
    if (base.pi_power != 0 && *q != 1) fail("only whole powers of \u03C0 are supported", position);
    Value v;
    v.terms[0] = 1;
    v.pi_power = base.pi_power * static_cast<int>(*p);
    v.pi_position = base.pi_position;
    v.arc = base.arc;
    const Number& b = base.parts[0];
    guarded(position, [&] {
        if (b.is_zero() && *p < 0) fail("0 to a negative power", position);
        if (!b.is_exact()) {
            const double x = b.to_double();
            if (x < 0 && *q != 1) fail("a fractional power of a negative number", position);
            v.parts[0] = Number::approximate(std::pow(x, r.to_double()));
            return;
        }
        Number whole(1);
        for (std::int64_t k = 0; k < (*p < 0 ? -*p : *p); ++k) whole *= b;
        if (*p < 0) whole = Number(1) / whole;
        if (*q == 1) {
            v.parts[0] = whole;
        } else if (*q == 2) {
            v.parts[0] = root_of(whole, position);
        } else {
            if (whole.sign() < 0) fail("a fractional power of a negative number", position);
            v.parts[0] = Number::approximate(std::pow(whole.to_double(), 1.0 / static_cast<double>(*q)));
        }
    });
    return v;
}

Value ExpressionParser::function() {
    const Token& t = advance();
    const std::size_t position = t.begin;
    const Function f = function_of(t);
    std::string name(t.text);
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    // cos^-1(x), cos^{-1}(x): the inverse functions.
    const bool inverse_mark = f == Function::Cos || f == Function::Sin || f == Function::Tan;
    if (inverse_mark && at(TokenKind::Power)) {
        const bool braced = peek(1).kind == TokenKind::LeftBrace;
        const std::size_t at_minus = braced ? 2 : 1;
        if (peek(at_minus).kind == TokenKind::Minus && peek(at_minus + 1).kind == TokenKind::Number &&
            peek(at_minus + 1).text == "1" && (!braced || peek(at_minus + 2).kind == TokenKind::RightBrace)) {
            for (std::size_t n = 0; n < at_minus + 2 + (braced ? 1 : 0); ++n) advance();
            return arc("a" + name, position);
        }
        fail("write " + name + "(x)^2 for a power, or " + name + "^-1(x) for the inverse", peek().begin);
    }
    switch (f) {
    case Function::Cos:
    case Function::Sin:
    case Function::Tan: return trig(name, position);
    case Function::Acos:
    case Function::Asin:
    case Function::Atan: return arc(name, position);
    case Function::Exp:
    case Function::E: return exponential(position);
    case Function::None: break;
    }
    expected_number();
}

// The argument of a function: '(' sum [unit] ')', or a number with its unit (cos 15°).
Value ExpressionParser::argument(const std::string& name, bool angle, AngleMark& mark, std::size_t& mark_position) {
    const bool spaces = m_space_separates;
    const unsigned units = m_seen_units;
    m_space_separates = false;
    m_seen_units = 0;
    Value v;
    if (accept(TokenKind::LeftParen)) {
        v = sum();
        if (angle) mark = angle_mark(mark_position);
        if (!accept(TokenKind::RightParen)) fail("expected ')' to close the argument of " + name, peek().begin);
    } else if (accept(TokenKind::LeftBrace)) {
        v = sum();
        if (angle) mark = angle_mark(mark_position);
        if (!accept(TokenKind::RightBrace)) fail("expected '}' to close the argument of " + name, peek().begin);
    } else if (at(TokenKind::Number)) {
        v = literal();
        if (angle) mark = angle_mark(mark_position);
    } else {
        fail("write the argument of " + name + " in parentheses: " + name + "(...)", peek().begin);
    }
    m_space_separates = spaces;
    m_seen_units = units;
    forget_digits(v);
    return v;
}

// cos, sin, tan of an angle (degrees unless with π or rad): exact at multiples of 15°.
Value ExpressionParser::trig(const std::string& name, std::size_t position) {
    AngleMark mark = AngleMark::None;
    std::size_t mark_position = 0;
    const Value x = argument(name, true, mark, mark_position);
    if (x.has_unit) fail(name + " of i, j or k is not supported", position);
    const Angle a = angle_of(x, mark, mark_position);
    Value v;
    v.terms[0] = 1;
    guarded(position, [&] {
        const Number c = cos_of(a);
        const Number s = sin_of(a);
        if (name == "cos") {
            v.parts[0] = c;
        } else if (name == "sin") {
            v.parts[0] = s;
        } else {
            if (c.is_zero()) fail("tan is undefined there (cos = 0)", position);
            v.parts[0] = s / c;
        }
    });
    return v;
}

// acos, asin, atan of a number: an angle in radians, r·π, exact at multiples of 15°.
Value ExpressionParser::arc(const std::string& name, std::size_t position) {
    AngleMark mark = AngleMark::None;
    std::size_t mark_position = 0;
    const Value x = argument(name, false, mark, mark_position);
    if (x.has_unit || x.pi_power != 0) fail(name + " takes a number, not i, j, k or \u03C0", position);
    const Number& n = x.parts[0];
    Value v;
    v.terms[0] = 1;
    v.pi_power = 1;
    v.pi_position = position;
    v.arc = true;
    guarded(position, [&] {
        Number degrees;
        try {
            if (name == "acos" || name == "arccos") {
                degrees = acos_of(n).degrees;
            } else if (name == "asin" || name == "arcsin") {
                degrees = Number(90) - acos_of(n).degrees;
            } else {
                // atan x = sign(x)·acos(1/√(1 + x²))
                const Number c = Number(1) / (Number(1) + n * n).sqrt();
                degrees = acos_of(c).degrees;
                if (n.sign() < 0) degrees = -degrees;
            }
        } catch (const MathError&) {
            fail(name + " is undefined outside [-1, 1]", position);
        }
        v.parts[0] = degrees / Number(180);
    });
    return v;
}

// e^u or exp(u) of a pure quaternion u: [cos|u|, sin|u|·u/|u|], exact when |u| is a rational
// multiple of π whose cosine and sine are exact; e^x of a number is a decimal.
Value ExpressionParser::exponential(std::size_t position) {
    const bool caret = m_tokens[m_index - 1].text == "e";
    if (caret) advance(); // '^'
    if (!caret && !at(TokenKind::LeftParen)) fail("write exp(...) with its argument in parentheses", peek().begin);
    const std::size_t exponent_position = peek().begin;
    const bool spaces = m_space_separates;
    const unsigned units = m_seen_units;
    m_space_separates = false;
    m_seen_units = 0;
    const Value u = factor();
    m_space_separates = spaces;
    m_seen_units = units;
    Value v;
    v.terms = {1, 1, 1, 1};
    guarded(position, [&] {
        if (!u.has_unit) {
            const double x = u.parts[0].to_double() * std::pow(std::numbers::pi, u.pi_power);
            v.parts[0] = u.parts[0].is_zero() ? Number(1) : Number::approximate(std::exp(x));
            v.terms = {1, 0, 0, 0};
            return;
        }
        if (!u.parts[0].is_zero()) {
            fail("the exponent of e must be a pure quaternion (no real part), such as \u03C0/4 k", exponent_position);
        }
        if (u.pi_power != 0 && u.pi_power != 1) fail("the exponent may have \u03C0 once at most", u.pi_position);
        v.has_unit = true;
        const Number n = u.parts[1] * u.parts[1] + u.parts[2] * u.parts[2] + u.parts[3] * u.parts[3];
        if (n.is_zero()) {
            v.parts[0] = Number(1);
            return;
        }
        const Number length = n.sqrt(); // |u|, times π when pi_power is 1
        if (u.pi_power == 1 && length.is_exact() && length.exact().is_rational()) {
            const Angle half = Angle::from_pi_radians(length.exact().rational());
            const Number s = sin_of(half) / length;
            v.parts[0] = cos_of(half);
            for (std::size_t i = 1; i < 4; ++i) v.parts[i] = s * u.parts[i];
            return;
        }
        const double scale = u.pi_power == 1 ? std::numbers::pi : 1.0;
        const double l = length.to_double() * scale;
        v.parts[0] = Number::approximate(std::cos(l));
        for (std::size_t i = 1; i < 4; ++i) {
            v.parts[i] = u.parts[i].is_zero() ? Number(0) : Number::approximate(std::sin(l) / l * u.parts[i].to_double() * scale);
        }
    });
    return v;
}

} // namespace qtutor::detail
