#include <functional>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/input/input_lexer.hpp"
#include "qtutor/core/input/input_parser.hpp"

using namespace qtutor;

namespace {

Exact root(std::int64_t n, Rational c = 1) { return Exact::sqrt_of(n, c); }
Number frac(std::int64_t a, std::int64_t b) { return Rational(a, b); }

// Succeeds when parse(text) throws an InputError whose message contains
// `fragment`, whose input is `text` and whose position is `position`.
testing::AssertionResult input_error(const std::function<void(std::string_view)>& parse, const std::string& text,
                                     std::string_view fragment, std::size_t position) {
    try {
        parse(text);
    } catch (const InputError& e) {
        const std::string_view message = e.what();
        if (message.find(fragment) == std::string_view::npos) {
            return testing::AssertionFailure() << "'" << text << "': message \"" << message << "\" lacks \"" << fragment
                                               << "\"";
        }
        if (e.position() != position) {
            return testing::AssertionFailure() << "'" << text << "': position " << e.position() << ", expected "
                                               << position << " (" << message << ")";
        }
        if (e.input() != text) return testing::AssertionFailure() << "input is '" << e.input() << "'";
        return testing::AssertionSuccess();
    } catch (const std::exception& e) {
        return testing::AssertionFailure() << "'" << text << "': threw another exception: " << e.what();
    }
    return testing::AssertionFailure() << "'" << text << "': did not throw";
}

testing::AssertionResult number_error(const std::string& text, std::string_view fragment, std::size_t position) {
    return input_error([](std::string_view t) { parse_number(t); }, text, fragment, position);
}
testing::AssertionResult quaternion_error(const std::string& text, std::string_view fragment, std::size_t position) {
    return input_error([](std::string_view t) { parse_quaternion(t); }, text, fragment, position);
}
testing::AssertionResult vector_error(const std::string& text, std::string_view fragment, std::size_t position) {
    return input_error([](std::string_view t) { parse_vector(t); }, text, fragment, position);
}
testing::AssertionResult angle_error(const std::string& text, std::string_view fragment, std::size_t position) {
    return input_error([](std::string_view t) { parse_angle(t); }, text, fragment, position);
}

Quaternion quat(Number w, Number x, Number y, Number z) { return {std::move(w), std::move(x), std::move(y), std::move(z)}; }

// The degrees of an angle that must be exact.
Exact exact_degrees(const Angle& a) {
    EXPECT_TRUE(a.degrees.is_exact());
    return a.degrees.exact();
}

} // namespace

// ---- tokens ----

TEST(ParseTokens, SpellingsMapToKindsWithBytePositions) {
    const auto tokens = tokenize("2\u221A3 \u2212 \u03C0/4");
    ASSERT_EQ(tokens.size(), 8U);
    EXPECT_EQ(tokens[0].kind, TokenKind::Number);
    EXPECT_EQ(tokens[1].kind, TokenKind::Root);
    EXPECT_EQ(tokens[1].begin, 1U);
    EXPECT_EQ(tokens[1].end, 4U);
    EXPECT_EQ(tokens[2].kind, TokenKind::Number);
    EXPECT_EQ(tokens[2].begin, 4U);
    EXPECT_EQ(tokens[3].kind, TokenKind::Minus);
    EXPECT_EQ(tokens[3].begin, 6U);
    EXPECT_EQ(tokens[4].kind, TokenKind::Pi);
    EXPECT_EQ(tokens[5].kind, TokenKind::Divide);
    EXPECT_EQ(tokens[6].text, "4");
    EXPECT_EQ(tokens[7].kind, TokenKind::End);
    EXPECT_EQ(tokens[7].begin, std::string_view("2\u221A3 \u2212 \u03C0/4").size());
}

TEST(ParseTokens, LatexCommandsAndSpacing) {
    const auto tokens = tokenize("\\left( \\frac{1}{2}\\, \\cdot 90^{\\circ} \\right)");
    std::vector<TokenKind> kinds;
    for (const auto& t : tokens) kinds.push_back(t.kind);
    const std::vector<TokenKind> expected{TokenKind::LeftParen, TokenKind::Command,  TokenKind::LeftBrace,
                                          TokenKind::Number,    TokenKind::RightBrace, TokenKind::LeftBrace,
                                          TokenKind::Number,    TokenKind::RightBrace, TokenKind::Times,
                                          TokenKind::Number,    TokenKind::Degree,   TokenKind::RightParen,
                                          TokenKind::End};
    EXPECT_EQ(kinds, expected);
    EXPECT_EQ(tokens[1].text, "frac");
    EXPECT_EQ(tokens[10].text, "^{\\circ}");
}

TEST(ParseTokens, UnicodeSymbolsAndSpaces) {
    const auto tokens = tokenize("1\u00B72\u00D73\u00F74\u22C55\u00A0\u27E8\u27E9\u00B0");
    std::vector<TokenKind> kinds;
    for (const auto& t : tokens) kinds.push_back(t.kind);
    const std::vector<TokenKind> expected{TokenKind::Number, TokenKind::Times,     TokenKind::Number,
                                          TokenKind::Times,  TokenKind::Number,    TokenKind::Divide,
                                          TokenKind::Number, TokenKind::Times,     TokenKind::Number,
                                          TokenKind::LeftAngle, TokenKind::RightAngle, TokenKind::Degree,
                                          TokenKind::End};
    EXPECT_EQ(kinds, expected);
}

TEST(ParseTokens, UnreadableCharactersAreInputErrors) {
    const auto lex = [](std::string_view t) { tokenize(t); };
    EXPECT_TRUE(input_error(lex, "1 @ 2", "unexpected character '@'", 2));
    EXPECT_TRUE(input_error(lex, "1 \u20AC", "unexpected character '\u20AC'", 2));
    EXPECT_TRUE(input_error(lex, "1\xFF", "unexpected byte 0xFF", 1));
    EXPECT_TRUE(input_error(lex, "2 \\foo", "unknown LaTeX command '\\foo'", 2));
    EXPECT_TRUE(input_error(lex, "1 \\", "unexpected character '\\'", 2));
}

// ---- numbers ----

TEST(ParseNumber, IntegersFractionsAndDecimalsAreExact) {
    EXPECT_EQ(parse_number("2"), Number(2));
    EXPECT_EQ(parse_number("-3"), Number(-3));
    EXPECT_EQ(parse_number("007"), Number(7));
    EXPECT_EQ(parse_number("2/3"), frac(2, 3));
    EXPECT_EQ(parse_number("-1/3"), frac(-1, 3));
    EXPECT_EQ(parse_number("6/4"), frac(3, 2));
    EXPECT_EQ(parse_number("0.25"), frac(1, 4));
    EXPECT_EQ(parse_number("1.15"), frac(23, 20));
    EXPECT_EQ(parse_number(".5"), frac(1, 2));
    EXPECT_EQ(parse_number("1.50000000000000000000000"), frac(3, 2));
    EXPECT_EQ(parse_number("-0.125"), frac(-1, 8));
    EXPECT_TRUE(parse_number("0.1").is_exact());
    EXPECT_EQ(parse_number("9223372036854775807"), Number(std::int64_t{9223372036854775807}));
}

TEST(ParseNumber, SquareRoots) {
    EXPECT_EQ(parse_number("sqrt(2)"), Number(root(2)));
    EXPECT_EQ(parse_number("\u221A2"), Number(root(2)));
    EXPECT_EQ(parse_number("\u221A(2)"), Number(root(2)));
    EXPECT_EQ(parse_number("sqrt 2"), Number(root(2)));
    EXPECT_EQ(parse_number("SQRT(2)"), Number(root(2)));
    EXPECT_EQ(parse_number("sqrt(2)/2"), Number(root(2, Rational(1, 2))));
    EXPECT_EQ(parse_number("\u221A2/2"), Number(root(2, Rational(1, 2))));
    EXPECT_EQ(parse_number("2\u221A3"), Number(root(3, 2)));
    EXPECT_EQ(parse_number("2sqrt(3)"), Number(root(3, 2)));
    EXPECT_EQ(parse_number("2 * sqrt(3)"), Number(root(3, 2)));
    EXPECT_EQ(parse_number("1/sqrt(7)"), Number(root(7, Rational(1, 7))));
    EXPECT_EQ(parse_number("(sqrt(6)+sqrt(2))/4"), Number(root(6, Rational(1, 4)) + root(2, Rational(1, 4))));
    EXPECT_EQ(parse_number("-sqrt(3)/2"), Number(root(3, Rational(-1, 2))));
    EXPECT_EQ(parse_number("sqrt(8)"), Number(root(2, 2)));
    EXPECT_EQ(parse_number("sqrt(9)"), Number(3));
    EXPECT_EQ(parse_number("sqrt(1/2)"), Number(root(2, Rational(1, 2))));
    EXPECT_EQ(parse_number("sqrt(0.25)"), frac(1, 2));
    EXPECT_EQ(parse_number("sqrt(2)sqrt(3)"), Number(root(6)));
    EXPECT_EQ(parse_number("sqrt(2) * sqrt(2)"), Number(2));
    EXPECT_EQ(parse_number("sqrt(2+2)"), Number(2));
    EXPECT_TRUE(parse_number("(sqrt(6)-sqrt(2))/4").is_exact());
}

TEST(ParseNumber, UnicodeMinusSpacesAndOperators) {
    EXPECT_EQ(parse_number("\u22121/3"), frac(-1, 3));
    EXPECT_EQ(parse_number("\u2212\u221A3/2"), Number(root(3, Rational(-1, 2))));
    EXPECT_EQ(parse_number("  2 /  3 "), frac(2, 3));
    EXPECT_EQ(parse_number("2\u00A0+\u00A01"), Number(3));
    EXPECT_EQ(parse_number("2*3"), Number(6));
    EXPECT_EQ(parse_number("2\u00B73"), Number(6));
    EXPECT_EQ(parse_number("2\u00D73"), Number(6));
    EXPECT_EQ(parse_number("6\u00F74"), frac(3, 2));
    EXPECT_EQ(parse_number("1 + 2 - 4"), Number(-1));
    EXPECT_EQ(parse_number("2 - -3"), Number(5));
    EXPECT_EQ(parse_number("2*-3"), Number(-6));
    EXPECT_EQ(parse_number("+4"), Number(4));
    EXPECT_EQ(parse_number("1 + 2*3"), Number(7));
    EXPECT_EQ(parse_number("(1 + 2)*3"), Number(9));
    EXPECT_EQ(parse_number("(1 + 2)(3)"), Number(9));
    EXPECT_EQ(parse_number("2(1 + sqrt(2))"), Number(Exact(2) + root(2, 2)));
    EXPECT_EQ(parse_number("12/2/3"), Number(2)); // left to right
}

TEST(ParseNumber, SideBySideFactorsBindTighterThanDivision) {
    EXPECT_EQ(parse_number("1/2\u221A3"), Number(root(3, Rational(1, 6))));
    EXPECT_EQ(parse_number("2\u221A3/3"), Number(root(3, Rational(2, 3))));
    EXPECT_EQ(parse_number("1/2(1+1)"), frac(1, 4));
}

TEST(ParseNumber, Latex) {
    EXPECT_EQ(parse_number("\\frac{\\sqrt{2}}{2}"), Number(root(2, Rational(1, 2))));
    EXPECT_EQ(parse_number("\\sqrt{3}/2"), Number(root(3, Rational(1, 2))));
    EXPECT_EQ(parse_number("\\sqrt{2}"), Number(root(2)));
    EXPECT_EQ(parse_number("\\sqrt2"), Number(root(2)));
    EXPECT_EQ(parse_number("\\frac{1}{\\sqrt{7}}"), Number(root(7, Rational(1, 7))));
    EXPECT_EQ(parse_number("-\\frac{1}{3}"), frac(-1, 3));
    EXPECT_EQ(parse_number("\\dfrac{2}{3}"), frac(2, 3));
    EXPECT_EQ(parse_number("2\\frac{1}{4}"), frac(1, 2));
    EXPECT_EQ(parse_number("2 \\cdot 3"), Number(6));
    EXPECT_EQ(parse_number("2 \\times 3"), Number(6));
    EXPECT_EQ(parse_number("6 \\div 4"), frac(3, 2));
    EXPECT_EQ(parse_number("\\left(1 + 2\\right)/3"), Number(1));
    EXPECT_EQ(parse_number("\\frac{\\sqrt{6}+\\sqrt{2}}{4}"), Number(root(6, Rational(1, 4)) + root(2, Rational(1, 4))));
    EXPECT_EQ(parse_number("2\\,\\sqrt{3}"), Number(root(3, 2)));
}

TEST(ParseNumber, RootErrorsPointAtTheRoot) {
    EXPECT_TRUE(number_error("sqrt(-2)", "sqrt of a negative number", 0));
    EXPECT_TRUE(number_error("1 + \u221A(-3)", "sqrt of a negative number", 4));
    EXPECT_TRUE(number_error("\u221A\u22122", "sqrt of a negative number", 0));
    EXPECT_TRUE(number_error("sqrt(sqrt(2))", "nested roots are not supported", 0));
    EXPECT_TRUE(number_error("2 + sqrt(1 + sqrt(2))", "nested roots are not supported", 4));
    EXPECT_TRUE(number_error("\\sqrt{\\sqrt{2}}", "nested roots are not supported", 0));
}

// What 64-bit arithmetic refused before the big integers: exact now, whatever the length.
TEST(ParseNumber, LongNumbersAreExact) {
    const auto big = [](std::string_view digits) { return Number(Integer::from_decimal(digits)); };
    EXPECT_EQ(parse_number("99999999999999999999"), big("99999999999999999999"));
    EXPECT_EQ(parse_number("1 + 99999999999999999999"), big("100000000000000000000"));
    EXPECT_EQ(parse_number("9223372036854775808"), big("9223372036854775808"));
    EXPECT_EQ(parse_number("0.0000000000000000001"), Number(Rational(1, Integer::power_of_ten(19))));
    EXPECT_EQ(parse_number("3037000500*3037000500"), big("9223372037000250000"));
    EXPECT_EQ(parse_number("9223372036854775807 + 1"), big("9223372036854775808"));
    EXPECT_EQ(parse_number("1/9223372036854775807 + 1/9223372036854775806"),
              Number(Rational(big("18446744073709551613").exact().rational().num(),
                              big("85070591730234615838173535747377725442").exact().rational().num())));
    // √2/2 to 38 decimals, read digit for digit.
    const Number root_half = parse_number("0.70710678118654752440084436210484903928");
    EXPECT_EQ(root_half, Number(Rational(Integer::from_decimal("70710678118654752440084436210484903928"),
                                         Integer::power_of_ten(38))));
}

// Only sizes no homework has are refused, with the limit named, at the number or the operator.
TEST(ParseNumber, AbsurdlyLongNumbersAreRefusedNamingTheLimit) {
    const std::string too_long(10'001, '7');
    EXPECT_TRUE(number_error(too_long, "number too large: more than 10000 digits", 0));
    EXPECT_TRUE(number_error("1 + " + too_long, "number too large: more than 10000 digits", 4));
    const std::string half = "1" + std::string(6'000, '0');
    EXPECT_TRUE(number_error(half + "*" + half, "number too large: more than 10000 digits", half.size()));
    EXPECT_NO_THROW(parse_number(std::string(10'000, '7')));
}

TEST(ParseNumber, DivisionByZeroPointsAtTheOperator) {
    EXPECT_TRUE(number_error("1/0", "division by zero", 1));
    EXPECT_TRUE(number_error("1 / (2 - 2)", "division by zero", 2));
    EXPECT_TRUE(number_error("3 \u00F7 0", "division by zero", 2));
    EXPECT_TRUE(number_error("\\frac{1}{0}", "division by zero", 0));
}

TEST(ParseNumber, MalformedInput) {
    EXPECT_TRUE(number_error("", "empty input: expected a number", 0));
    EXPECT_TRUE(number_error("   ", "empty input: expected a number", 3));
    EXPECT_TRUE(number_error("2 3", "unexpected text after the number", 2));
    EXPECT_TRUE(number_error("2i", "unexpected text after the number", 1));
    EXPECT_TRUE(number_error("1,5", "unexpected text after the number", 1));
    EXPECT_TRUE(number_error("1 +", "expected a number", 3));
    EXPECT_TRUE(number_error("\u2212", "expected a number", 3));
    EXPECT_TRUE(number_error("x", "expected a number, found 'x'", 0));
    EXPECT_TRUE(number_error("2 * )", "expected a number, found ')'", 4));
    EXPECT_TRUE(number_error("(1 + 2", "expected ')' to close the parenthesis", 6));
    EXPECT_TRUE(number_error("(1 + 2]", "expected ')' to close the parenthesis", 6));
    EXPECT_TRUE(number_error("pi", "\u03C0 is only allowed in an angle", 0));
    EXPECT_TRUE(number_error("2\u03C0", "\u03C0 is only allowed in an angle", 1));
    EXPECT_TRUE(number_error("\\frac12", "expected '{' after \\frac", 5));
    EXPECT_TRUE(number_error("\\frac{1}{2", "expected '}' to close the argument of \\frac", 10));
    EXPECT_TRUE(number_error("1 @ 2", "unexpected character '@'", 2));
    EXPECT_TRUE(number_error("{1", "expected '}' to close the brace", 2));
}

TEST(ParseNumber, DeepNestingIsAnErrorNotACrash) {
    EXPECT_EQ(parse_number(std::string(150, '(') + "2" + std::string(150, ')')), Number(2));
    EXPECT_TRUE(number_error(std::string(300, '(') + "2" + std::string(300, ')'), "nested too deeply", 200));
    EXPECT_TRUE(number_error(std::string(100000, '(') + "2", "nested too deeply", 200));
    EXPECT_TRUE(number_error(std::string(100000, '-') + "2", "nested too deeply", 200));
    std::string roots;
    for (int i = 0; i < 1000; ++i) roots += "\u221A";
    EXPECT_TRUE(number_error(roots + "2", "nested too deeply", 600));
}

// ---- quaternions ----

TEST(ParseQuaternion, BracketForms) {
    EXPECT_EQ(parse_quaternion("[5,3,1,7]"), quat(5, 3, 1, 7));
    EXPECT_EQ(parse_quaternion(" [ 2, 1, 0, -1 ] "), quat(2, 1, 0, -1));
    EXPECT_EQ(parse_quaternion("[sqrt(2)/2, 1/2, 0, 1/2]"), quat(root(2, Rational(1, 2)), frac(1, 2), 0, frac(1, 2)));
    EXPECT_EQ(parse_quaternion("[\u221A3/2, 0, 0, 1/2]"), quat(root(3, Rational(1, 2)), 0, 0, frac(1, 2)));
    EXPECT_EQ(parse_quaternion("[(1+2), 3, 4, 5]"), quat(3, 3, 4, 5));
    EXPECT_EQ(parse_quaternion("[\\frac{2}{\\sqrt{6}}, \\frac{1}{\\sqrt{6}}, 0, -\\frac{1}{\\sqrt{6}}]"),
              quat(root(6, Rational(1, 3)), root(6, Rational(1, 6)), 0, root(6, Rational(-1, 6))));
}

TEST(ParseQuaternion, RealPartAndVectorPart) {
    EXPECT_EQ(parse_quaternion("[5, (2,6,-4)]"), quat(5, 2, 6, -4));
    EXPECT_EQ(parse_quaternion("[5, <2,6,-4>]"), quat(5, 2, 6, -4));
    EXPECT_EQ(parse_quaternion("[5,[2,6,-4]]"), quat(5, 2, 6, -4));
    EXPECT_EQ(parse_quaternion("[5, \u27E82, 6, \u22124\u27E9]"), quat(5, 2, 6, -4));
    EXPECT_EQ(parse_quaternion("[0, (1/3, 2/3, 2/3)]"), quat(0, frac(1, 3), frac(2, 3), frac(2, 3)));
    EXPECT_EQ(parse_quaternion("[\\frac{\\sqrt{2}}{2}, \\left(\\frac{1}{2}, 0, \\frac{1}{2}\\right)]"),
              quat(root(2, Rational(1, 2)), frac(1, 2), 0, frac(1, 2)));
}

TEST(ParseQuaternion, AlgebraicForm) {
    EXPECT_EQ(parse_quaternion("5+2i+6j-4k"), quat(5, 2, 6, -4));
    EXPECT_EQ(parse_quaternion("6j - 4k + 5 + 2i"), quat(5, 2, 6, -4));
    EXPECT_EQ(parse_quaternion("i - k"), quat(0, 1, 0, -1));
    EXPECT_EQ(parse_quaternion("-j"), quat(0, 0, -1, 0));
    EXPECT_EQ(parse_quaternion("\u2212j"), quat(0, 0, -1, 0));
    EXPECT_EQ(parse_quaternion("2 + 3k"), quat(2, 0, 0, 3));
    EXPECT_EQ(parse_quaternion("10 + i + 2j + 3k"), quat(10, 1, 2, 3));
    EXPECT_EQ(parse_quaternion("5"), quat(5, 0, 0, 0));
    EXPECT_EQ(parse_quaternion("0"), quat(0, 0, 0, 0));
    EXPECT_EQ(parse_quaternion("3 * j"), quat(0, 0, 3, 0));
    EXPECT_EQ(parse_quaternion("(1 + i)/2"), quat(frac(1, 2), frac(1, 2), 0, 0));
    EXPECT_EQ(parse_quaternion("2(1 - k)"), quat(2, 0, 0, -2));
}

TEST(ParseQuaternion, UnitsScaleTheWholeCoefficient) {
    const Number h = root(2, Rational(1, 2));
    EXPECT_EQ(parse_quaternion("sqrt(2)/2 + sqrt(2)/2 i"), quat(h, h, 0, 0));
    EXPECT_EQ(parse_quaternion("\u221A2/2 + \u221A2/2i"), quat(h, h, 0, 0));
    EXPECT_EQ(parse_quaternion("1/2 i"), quat(0, frac(1, 2), 0, 0));
    EXPECT_EQ(parse_quaternion("-1/2 j"), quat(0, 0, frac(-1, 2), 0));
    EXPECT_EQ(parse_quaternion("2i/3"), quat(0, frac(2, 3), 0, 0));
    EXPECT_EQ(parse_quaternion("i/2"), quat(0, frac(1, 2), 0, 0));
    EXPECT_EQ(parse_quaternion("1/2\u221A6 k"), quat(0, 0, 0, root(6, Rational(1, 12))));
    EXPECT_EQ(parse_quaternion("\\frac{\\sqrt{3}}{2} + \\frac{1}{2}\\vec{k}"), quat(root(3, Rational(1, 2)), 0, 0, frac(1, 2)));
    EXPECT_EQ(parse_quaternion("5+2\\vec{i}+6\\vec{j}-4\\mathbf{k}"), quat(5, 2, 6, -4));
}

TEST(ParseQuaternion, ComponentErrors) {
    EXPECT_TRUE(quaternion_error("[1,2,3]", "a quaternion has 4 components, found 3", 6));
    EXPECT_TRUE(quaternion_error("[1,2,3,4,5]", "a quaternion has 4 components, found 5", 9));
    EXPECT_TRUE(quaternion_error("[1,2,3,4,5,6]", "found 6", 9));
    EXPECT_TRUE(quaternion_error("[1, 2]", "a quaternion has 4 components, found 2 (or write [a, (x, y, z)])", 5));
    EXPECT_TRUE(quaternion_error("[1,2,3,4", "expected ']' to close the quaternion", 8));
    EXPECT_TRUE(quaternion_error("[3,1 2,1]", "expected ',' or ']' after a component", 5));
    EXPECT_TRUE(quaternion_error("[1,2,3,4)", "expected ',' or ']' after a component", 8));
    EXPECT_TRUE(quaternion_error("[1,2,3,4] x", "unexpected text after the quaternion", 10));
    EXPECT_TRUE(quaternion_error("[1,,2,3]", "expected a number, found ','", 3));
    EXPECT_TRUE(quaternion_error("[]", "expected a number, found ']'", 1));
    EXPECT_TRUE(quaternion_error("[", "expected a number", 1));
    EXPECT_TRUE(quaternion_error("[1,2,3,1/0]", "division by zero", 8));
    EXPECT_TRUE(quaternion_error("[1, 2i, 0, 0]", "expected ',' or ']' after a component", 5));
}

TEST(ParseQuaternion, VectorPartErrors) {
    EXPECT_TRUE(quaternion_error("[1, (2,3,4), 5]", "expected ']' to close the quaternion", 11));
    EXPECT_TRUE(quaternion_error("[1, (2,3,4)", "expected ']' to close the quaternion", 11));
    EXPECT_TRUE(quaternion_error("[(1,2,3), 4]", "a vector part goes right after the real part", 1));
    EXPECT_TRUE(quaternion_error("[1, 2, (3,4,5)]", "a vector part goes right after the real part", 7));
    EXPECT_TRUE(quaternion_error("[1, (2,3)]", "a vector has 3 components, found 2", 8));
    EXPECT_TRUE(quaternion_error("(1,2,3,4)", "write a quaternion in square brackets", 0));
}

// A scalar factor before a parenthesised quaternion multiplies the whole quotient
// (i, j and k cannot be divided by); without units juxtaposition still binds tighter.
TEST(ParseQuaternion, ScalarFactorBeforeAParenthesisedQuaternion) {
    EXPECT_EQ(parse_quaternion("1/12(1 - i - j + k)"), quat(frac(1, 12), frac(-1, 12), frac(-1, 12), frac(1, 12)));
    EXPECT_EQ(parse_quaternion("2(1+i)"), quat(2, 2, 0, 0));
    EXPECT_EQ(parse_quaternion("(1+i)/2"), quat(frac(1, 2), frac(1, 2), 0, 0));
    EXPECT_EQ(parse_quaternion("-1/2(1+i)"), quat(frac(-1, 2), frac(-1, 2), 0, 0));
    EXPECT_EQ(parse_quaternion("1/2(1+1)(1+i)"), quat(frac(1, 4), frac(1, 4), 0, 0));
    EXPECT_EQ(parse_quaternion("1/2(1+i)(2)"), quat(1, 1, 0, 0));
    EXPECT_EQ(parse_number("1/2(1+1)"), frac(1, 4));
    EXPECT_TRUE(quaternion_error("1/(2i)", "cannot divide by i, j or k", 1));
    EXPECT_TRUE(quaternion_error("1/2(1+i)(1+j)", "i, j and k can only be multiplied by numbers", 8));
}

TEST(ParseQuaternion, AlgebraicErrors) {
    EXPECT_TRUE(quaternion_error("", "empty input: expected a quaternion", 0));
    EXPECT_TRUE(quaternion_error("i + 2i", "the unit i appears more than once", 5));
    EXPECT_TRUE(quaternion_error("2 + 3k - k", "the unit k appears more than once", 9));
    EXPECT_TRUE(quaternion_error("j + \\vec{j}", "the unit j appears more than once", 4));
    EXPECT_TRUE(quaternion_error("i*j", "i, j and k can only be multiplied by numbers", 1));
    EXPECT_TRUE(quaternion_error("i j", "i, j and k can only be multiplied by numbers", 2));
    EXPECT_TRUE(quaternion_error("1/i", "cannot divide by i, j or k", 1));
    EXPECT_TRUE(quaternion_error("sqrt(i)", "sqrt of i, j or k is not supported", 0));
    EXPECT_TRUE(quaternion_error("ij", "expected a number, found 'ij'", 0));
    EXPECT_TRUE(quaternion_error("2 + 3i 4", "unexpected text after the quaternion", 7));
    EXPECT_TRUE(quaternion_error("1 + pi i", "\u03C0 is only allowed in an angle", 4));
    EXPECT_TRUE(quaternion_error("\\vec{x}", "expected i, j or k in \\vec{...}", 5));
    EXPECT_TRUE(quaternion_error("2 + i -", "expected a number", 7));
}

// ---- vectors ----

TEST(ParseVector, AllBracketStyles) {
    const Vec3 v{1, 2, 3};
    EXPECT_EQ(parse_vector("(1,2,3)"), v);
    EXPECT_EQ(parse_vector("<1, 2, 3>"), v);
    EXPECT_EQ(parse_vector("[1, 2, 3]"), v);
    EXPECT_EQ(parse_vector("\u27E81, 2, 3\u27E9"), v);
    EXPECT_EQ(parse_vector("\\langle 1, 2, 3 \\rangle"), v);
    EXPECT_EQ(parse_vector("\\left(1, 2, 3\\right)"), v);
    EXPECT_EQ(parse_vector("<0,1,2>"), (Vec3{0, 1, 2}));
    EXPECT_EQ(parse_vector("(1/3, 2/3, 2/3)"), (Vec3{frac(1, 3), frac(2, 3), frac(2, 3)}));
    EXPECT_EQ(parse_vector(" ( -1 , sqrt(2) , (1+1)/4 ) "), (Vec3{-1, root(2), frac(1, 2)}));
    EXPECT_EQ(parse_vector("(1/\u221A2, 0, 1/\u221A2)"), (Vec3{root(2, Rational(1, 2)), 0, root(2, Rational(1, 2))}));
}

TEST(ParseVector, Errors) {
    EXPECT_TRUE(vector_error("", "empty input: expected a vector", 0));
    EXPECT_TRUE(vector_error("(1,2)", "a vector has 3 components, found 2", 4));
    EXPECT_TRUE(vector_error("(1,2,3,4)", "a vector has 3 components, found 4", 7));
    EXPECT_TRUE(vector_error("(1,2,3", "expected ')' to close the vector", 6));
    EXPECT_TRUE(vector_error("<1,2,3", "expected '>' to close the vector", 6));
    EXPECT_TRUE(vector_error("(1,2,3]", "expected ',' or ')' after a component", 6));
    EXPECT_TRUE(vector_error("[1,2,3)", "expected ',' or ']' after a component", 6));
    EXPECT_TRUE(vector_error("1,2,3", "expected a vector such as (1, 2, 3)", 0));
    EXPECT_TRUE(vector_error("(1)", "expected a vector such as (1, 2, 3)", 0));
    EXPECT_TRUE(vector_error("(1,2,3) 4", "unexpected text after the vector", 8));
    EXPECT_TRUE(vector_error("(1, sqrt(-1), 0)", "sqrt of a negative number", 4));
    EXPECT_TRUE(vector_error("(i, 0, 0)", "expected a number, found 'i'", 1));
}

// ---- angles ----

TEST(ParseAngle, DegreesByDefault) {
    EXPECT_EQ(exact_degrees(parse_angle("90")), Exact(90));
    EXPECT_EQ(exact_degrees(parse_angle("90\u00B0")), Exact(90));
    EXPECT_EQ(exact_degrees(parse_angle("90deg")), Exact(90));
    EXPECT_EQ(exact_degrees(parse_angle("90 deg")), Exact(90));
    EXPECT_EQ(exact_degrees(parse_angle("90 degrees")), Exact(90));
    EXPECT_EQ(exact_degrees(parse_angle("90^\\circ")), Exact(90));
    EXPECT_EQ(exact_degrees(parse_angle("90^{\\circ}")), Exact(90));
    EXPECT_EQ(exact_degrees(parse_angle("22.5")), Exact(Rational(45, 2)));
    EXPECT_EQ(exact_degrees(parse_angle("-60")), Exact(-60));
    EXPECT_EQ(exact_degrees(parse_angle("\u221260\u00B0")), Exact(-60));
    EXPECT_EQ(exact_degrees(parse_angle("180/4")), Exact(45));
    EXPECT_EQ(exact_degrees(parse_angle("0")), Exact(0));
}

TEST(ParseAngle, MultiplesOfPiAreExactRadians) {
    EXPECT_EQ(exact_degrees(parse_angle("pi/2")), Exact(90));
    EXPECT_EQ(exact_degrees(parse_angle("\u03C0/4")), Exact(45));
    EXPECT_EQ(exact_degrees(parse_angle("pi/2 rad")), Exact(90));
    EXPECT_EQ(exact_degrees(parse_angle("pi/2rad")), Exact(90));
    EXPECT_EQ(exact_degrees(parse_angle("2pi/3")), Exact(120));
    EXPECT_EQ(exact_degrees(parse_angle("2\u03C0/3")), Exact(120));
    EXPECT_EQ(exact_degrees(parse_angle("pi")), Exact(180));
    EXPECT_EQ(exact_degrees(parse_angle("-pi/3")), Exact(-60));
    EXPECT_EQ(exact_degrees(parse_angle("0.5pi")), Exact(90));
    EXPECT_EQ(exact_degrees(parse_angle("3*pi/2")), Exact(270));
    EXPECT_EQ(exact_degrees(parse_angle("pi/6 + pi/12")), Exact(45));
    EXPECT_EQ(exact_degrees(parse_angle("\\frac{\\pi}{8}")), Exact(Rational(45, 2)));
    EXPECT_EQ(exact_degrees(parse_angle("PI/2 RAD")), Exact(90));
    EXPECT_EQ(exact_degrees(parse_angle("pi/3 radians")), Exact(60));
    EXPECT_EQ(exact_degrees(parse_angle("0 rad")), Exact(0));
}

TEST(ParseAngle, PlainRadiansAreApproximate) {
    const Angle one = parse_angle("1 rad");
    EXPECT_FALSE(one.degrees.is_exact());
    EXPECT_NEAR(one.degrees.to_double(), 57.29577951308232, 1e-9);
    EXPECT_NEAR(parse_angle("1.2rad").degrees.to_double(), 68.75493541569878, 1e-9);
    EXPECT_NEAR(parse_angle("1.2 rad").degrees.to_double(), 68.75493541569878, 1e-9);
    EXPECT_FALSE(parse_angle("1.2 rad").degrees.is_exact());
    EXPECT_NEAR(parse_angle("1/2 radian").degrees.to_double(), 28.64788975654116, 1e-9);
    // Irrational degrees are not an exact Angle: kept as decimals.
    const Angle surd = parse_angle("sqrt(2)");
    EXPECT_FALSE(surd.degrees.is_exact());
    EXPECT_NEAR(surd.degrees.to_double(), 1.4142135623730951, 1e-12);
    EXPECT_NEAR(parse_angle("sqrt(2) pi").degrees.to_double(), 254.55844122715712, 1e-9);
}

TEST(ParseAngle, Errors) {
    EXPECT_TRUE(angle_error("", "empty input: expected an angle", 0));
    EXPECT_TRUE(angle_error("pi/2 deg", "an angle written with \u03C0 is in radians, not degrees", 5));
    EXPECT_TRUE(angle_error("\u03C0/2\u00B0", "in radians, not degrees", 4));
    EXPECT_TRUE(angle_error("pi + 30", "cannot add a multiple of \u03C0 and a plain number", 3));
    EXPECT_TRUE(angle_error("1/2 pi", "an angle must be a number of degrees or a multiple of \u03C0", 4));
    EXPECT_TRUE(angle_error("pi*pi", "an angle must be a number of degrees or a multiple of \u03C0", 0));
    EXPECT_TRUE(angle_error("90 foo", "unexpected text after the angle", 3));
    EXPECT_TRUE(angle_error("90\u00B0\u00B0", "unexpected text after the angle", 4));
    EXPECT_TRUE(angle_error("90 rad deg", "unexpected text after the angle", 7));
    EXPECT_TRUE(angle_error("deg", "expected a number, found 'deg'", 0));
    EXPECT_TRUE(angle_error("sqrt(pi)", "sqrt of \u03C0 is not supported", 0));
    EXPECT_TRUE(angle_error("90/0", "division by zero", 2));
    EXPECT_TRUE(angle_error(std::string(10'001, '9') + " rad", "number too large: more than 10000 digits", 0));
    EXPECT_TRUE(angle_error("i", "expected a number, found 'i'", 0));
}
