#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/input/answer_reader.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/math/trig.hpp"
#include "qtutor/core/solve/solve.hpp"
#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/input/input_lexer.hpp"
#include "qtutor/core/input/input_parser.hpp"

using namespace qtutor;

namespace {

Number root(std::int64_t n, Rational c = 1) { return Number(Exact::sqrt_of(n, c)); }
Number frac(std::int64_t a, std::int64_t b) { return Rational(a, b); }

// Per value of an answer: written as a literal, with a decimal point, its
// significant figures and its decimal places (0 for a value that is no literal).
std::vector<bool> literals(const StudentAnswer& a) {
    std::vector<bool> out;
    for (const auto& v : a.values) out.push_back(v.digits.has_value());
    return out;
}
std::vector<bool> decimals(const StudentAnswer& a) {
    std::vector<bool> out;
    for (const auto& v : a.values) out.push_back(v.digits && v.digits->decimal);
    return out;
}
std::vector<int> figures(const StudentAnswer& a) {
    std::vector<int> out;
    for (const auto& v : a.values) out.push_back(v.digits ? v.digits->significant_figures : 0);
    return out;
}
std::vector<int> places(const StudentAnswer& a) {
    std::vector<int> out;
    for (const auto& v : a.values) out.push_back(v.digits ? v.digits->decimal_places : 0);
    return out;
}

// The answer read from text; a failure (with the reader's message) when it is invalid.
StudentAnswer read(std::string_view text, AnswerShape shape) {
    const ReadAnswer r = read_answer(text, shape);
    if (const auto* bad = std::get_if<InvalidAnswer>(&r)) {
        ADD_FAILURE() << "'" << text << "' is invalid: " << bad->message << " at " << bad->position;
        return {};
    }
    return std::get<StudentAnswer>(r);
}

// Succeeds when text reads as exactly these values, in this shape.
testing::AssertionResult reads(std::string_view text, AnswerShape shape, const std::vector<Number>& values) {
    const ReadAnswer r = read_answer(text, shape);
    if (const auto* bad = std::get_if<InvalidAnswer>(&r)) {
        return testing::AssertionFailure() << "'" << text << "' is invalid: " << bad->message << " at " << bad->position;
    }
    const auto& a = std::get<StudentAnswer>(r);
    if (a.shape != shape) return testing::AssertionFailure() << "'" << text << "' read with another shape";
    if (a.values.size() != values.size()) {
        return testing::AssertionFailure() << "'" << text << "': " << a.values.size() << " values, expected " << values.size();
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
        const Number& value = a.values[i].value;
        if (!(value == values[i]) || value.is_exact() != values[i].is_exact()) {
            return testing::AssertionFailure() << "'" << text << "': value " << i << " is " << value.to_double()
                                               << (value.is_exact() ? " (exact)" : " (approximate)")
                                               << ", expected " << values[i].to_double();
        }
    }
    return testing::AssertionSuccess();
}

// Succeeds when text is invalid for the shape with a message containing `fragment` at `position`.
testing::AssertionResult invalid(std::string_view text, AnswerShape shape, std::string_view fragment, std::size_t position) {
    const ReadAnswer r = read_answer(text, shape);
    const auto* bad = std::get_if<InvalidAnswer>(&r);
    if (bad == nullptr) return testing::AssertionFailure() << "'" << text << "' was read";
    if (bad->message.find(fragment) == std::string::npos) {
        return testing::AssertionFailure() << "'" << text << "': message \"" << bad->message << "\" lacks \"" << fragment << "\"";
    }
    if (bad->position != position) {
        return testing::AssertionFailure() << "'" << text << "': position " << bad->position << ", expected " << position
                                           << " (" << bad->message << ")";
    }
    return testing::AssertionSuccess();
}

const Number h = frac(1, 2);
const Number r2h = root(2, Rational(1, 2));

} // namespace

// ---- quaternions ----

TEST(AnswerReaderQuaternion, BracketsParenthesesAndRealAndVector) {
    const auto Q = AnswerShape::Quaternion;
    EXPECT_TRUE(reads("[1, 2, 3, 4]", Q, {1, 2, 3, 4}));
    EXPECT_TRUE(reads("(1, 2, 3, 4)", Q, {1, 2, 3, 4}));
    EXPECT_TRUE(reads("<1, 2, 3, 4>", Q, {1, 2, 3, 4}));
    EXPECT_TRUE(reads("[5, (3, 1, 7)]", Q, {5, 3, 1, 7}));
    EXPECT_TRUE(reads("[5, <3, 1, 7>]", Q, {5, 3, 1, 7}));
    EXPECT_TRUE(reads("[5, \u27E83, 1, 7\u27E9]", Q, {5, 3, 1, 7}));
    EXPECT_TRUE(reads("[\u22121, 0, 0, \u22122/3]", Q, {-1, 0, 0, frac(-2, 3)}));
    EXPECT_TRUE(reads("\\left[\\frac{\\sqrt{2}}{2}, \\frac{1}{2}, 0, \\frac{1}{2}\\right]", Q, {r2h, h, 0, h}));
    EXPECT_TRUE(reads("[sqrt(2)/2, 1/2, 0, 1/2]", Q, {r2h, h, 0, h}));
    EXPECT_TRUE(reads("[1/\u221A7, 1/\u221A7, 2/\u221A7, -1/\u221A7]", Q,
                      {root(7, Rational(1, 7)), root(7, Rational(1, 7)), root(7, Rational(2, 7)), root(7, Rational(-1, 7))}));
    EXPECT_TRUE(reads("\\begin{bmatrix} 1 & 2 & 3 & 4 \\end{bmatrix}", Q, {1, 2, 3, 4}));
}

TEST(AnswerReaderQuaternion, UnitsInAnyOrderWithImplicitCoefficients) {
    const auto Q = AnswerShape::Quaternion;
    EXPECT_TRUE(reads("1 + 2i + 3j + 4k", Q, {1, 2, 3, 4}));
    EXPECT_TRUE(reads("4k + 3j + 1 + 2i", Q, {1, 2, 3, 4}));
    EXPECT_TRUE(reads("i - k", Q, {0, 1, 0, -1}));
    EXPECT_TRUE(reads("-j", Q, {0, 0, -1, 0}));
    EXPECT_TRUE(reads("2 + 3k", Q, {2, 0, 0, 3}));
    EXPECT_TRUE(reads("\u221A2/2 + \u221A2/2 i", Q, {r2h, r2h, 0, 0}));
    EXPECT_TRUE(reads("5 + 2\\vec{i} + 6\\vec{j} - 4\\vec{k}", Q, {5, 2, 6, -4}));
    EXPECT_TRUE(reads("(1/2)i \u2212 0.5k", Q, {0, h, 0, -h}));
}

TEST(AnswerReaderQuaternion, AScalarFactorBeforeParenthesesMultipliesThem) {
    const auto Q = AnswerShape::Quaternion;
    EXPECT_TRUE(reads("1/12(1 − i − j + k)", Q, {frac(1, 12), frac(-1, 12), frac(-1, 12), frac(1, 12)}));
    EXPECT_TRUE(reads("-1/2(1+i)", Q, {frac(-1, 2), frac(-1, 2), 0, 0}));
    EXPECT_TRUE(reads("(1+i)/2", Q, {h, h, 0, 0}));
}

TEST(AnswerReaderQuaternion, LabelsBeforeTheLastEqualsSignAreSkipped) {
    const auto Q = AnswerShape::Quaternion;
    EXPECT_TRUE(reads("q = [1, 2, 3, 4]", Q, {1, 2, 3, 4}));
    EXPECT_TRUE(reads("q\u2081q\u2082 = [6 - 2, (3, 4, 7)] = [4, 3, 4, 7]", Q, {4, 3, 4, 7}));
    EXPECT_TRUE(reads("q^{-1} = [1/10, -1/5, -1/5, -1/10]", Q, {frac(1, 10), frac(-1, 5), frac(-1, 5), frac(-1, 10)}));
    EXPECT_TRUE(reads("q \u2248 [0.707, 0.5, 0, 0.5]", Q, {frac(707, 1000), h, 0, h}));
}

// ---- numbers ----

TEST(AnswerReaderNumber, EveryNotationOfTheSameNumberIsExactlyEqual) {
    const auto S = AnswerShape::Scalar;
    for (const char* text : {"sqrt(2)/2", "\u221A2/2", "1/sqrt(2)", "1/\u221A2", "0.5*sqrt(2)", "0.5\u221A2",
                             "\\frac{\\sqrt{2}}{2}", "\\frac{1}{\\sqrt{2}}", "\\sqrt{2}/2", "sqrt(1/2)"}) {
        EXPECT_TRUE(reads(text, S, {r2h})) << text;
    }
    EXPECT_TRUE(reads("14", S, {14}));
    EXPECT_TRUE(reads("3/4", S, {frac(3, 4)}));
    EXPECT_TRUE(reads("\u22121/3", S, {frac(-1, 3)}));
    EXPECT_TRUE(reads("0.25", S, {frac(1, 4)}));
    EXPECT_TRUE(reads("2\u221A3", S, {root(3, 2)}));
    EXPECT_TRUE(reads("1/sqrt(7)", S, {root(7, Rational(1, 7))}));
    EXPECT_TRUE(reads("\\sqrt{3}/2", S, {root(3, Rational(1, 2))}));
    EXPECT_TRUE(reads("(\u221A6 + \u221A2)/4", S, {root(6, Rational(1, 4)) + root(2, Rational(1, 4))}));
    EXPECT_TRUE(reads("N(q) = 14", S, {14}));
    EXPECT_TRUE(reads("L(q) = \u221A9 = 3", S, {3}));
}

TEST(AnswerReaderNumber, PiIsTheApproximateNumberOutsideAngles) {
    const auto S = AnswerShape::Scalar;
    EXPECT_TRUE(reads("pi", S, {Number::approximate(std::numbers::pi)}));
    EXPECT_TRUE(reads("2\u03C0", S, {Number::approximate(2 * std::numbers::pi)}));
    EXPECT_TRUE(reads("\\pi/4", S, {Number::approximate(std::numbers::pi / 4)}));
}

TEST(AnswerReaderNumber, LiteralsKeepTheirDigits) {
    struct Case {
        const char* text;
        bool literal;
        bool decimal;
        int figures;
        int places;
    };
    const Case cases[] = {
        {"0.707", true, true, 3, 3},   {"-0.7071", true, true, 4, 4}, {"\u22120.707", true, true, 3, 3},
        {"0.0500", true, true, 3, 4},  {"65.90", true, true, 4, 2},   {"1.20", true, true, 3, 2},
        {"120", true, false, 3, 0},    {"66", true, false, 2, 0},     {"0", true, false, 0, 0},
        {"0.00", true, true, 0, 2},    {"(0.707)", true, true, 3, 3}, {"+0.5", true, true, 1, 1},
        {"sqrt(2)/2", false, false, 0, 0}, {"1/3", false, false, 0, 0}, {"0.707*2", false, false, 0, 0},
        {"1 + 0.5", false, false, 0, 0},
    };
    for (const auto& c : cases) {
        const StudentAnswer a = read(c.text, AnswerShape::Scalar);
        ASSERT_EQ(a.values.size(), 1U) << c.text;
        EXPECT_EQ(literals(a)[0], c.literal) << c.text;
        EXPECT_EQ(decimals(a)[0], c.decimal) << c.text;
        EXPECT_EQ(figures(a)[0], c.figures) << c.text;
        EXPECT_EQ(places(a)[0], c.places) << c.text;
    }
}

TEST(AnswerReaderNumber, EachComponentKeepsItsOwnDigits) {
    const StudentAnswer a = read("0.707 + 0.7071i - 0.50j + k", AnswerShape::Quaternion);
    ASSERT_EQ(a.values.size(), 4U);
    EXPECT_EQ(a.values[2].value, frac(-1, 2));
    EXPECT_EQ(figures(a), (std::vector<int>{3, 4, 2, 0}));
    EXPECT_EQ(literals(a), (std::vector<bool>{true, true, true, false}));
    const StudentAnswer b = read("[0.707, 1/2, 0, 12.50]", AnswerShape::Quaternion);
    EXPECT_EQ(decimals(b), (std::vector<bool>{true, false, false, true}));
    EXPECT_EQ(literals(b), (std::vector<bool>{true, false, true, true}));
    EXPECT_EQ(places(b), (std::vector<int>{3, 0, 0, 2}));
}

// ---- vectors and matrices ----

TEST(AnswerReaderVector, ParenthesesAngleBracketsAndUnits) {
    const auto V = AnswerShape::Vector;
    EXPECT_TRUE(reads("(1, 2, 3)", V, {1, 2, 3}));
    EXPECT_TRUE(reads("<1, 2, 3>", V, {1, 2, 3}));
    EXPECT_TRUE(reads("\u27E81, 2, 3\u27E9", V, {1, 2, 3}));
    EXPECT_TRUE(reads("\\langle 0, -2, 1 \\rangle", V, {0, -2, 1}));
    EXPECT_TRUE(reads("[1, 2, 3]", V, {1, 2, 3}));
    EXPECT_TRUE(reads("i + 2j - 3k", V, {1, 2, -3}));
    EXPECT_TRUE(reads("-2j + k", V, {0, -2, 1}));
    EXPECT_TRUE(reads("u' = (0, \u22122, 1)", V, {0, -2, 1}));
    EXPECT_TRUE(reads("\\begin{pmatrix} 0 \\\\ -2 \\\\ 1 \\end{pmatrix}", V, {0, -2, 1}));
    EXPECT_TRUE(reads("(1/\u221A2, 0, 1/\u221A2)", V, {r2h, 0, r2h}));
}

TEST(AnswerReaderMatrix, NestedListsAndLatexEnvironments) {
    const auto M = AnswerShape::Matrix;
    const std::vector<Number> rx{1, 0, 0, 0, 0, -1, 0, 1, 0};
    EXPECT_TRUE(reads("[[1, 0, 0], [0, 0, -1], [0, 1, 0]]", M, rx));
    EXPECT_TRUE(reads("((1, 0, 0), (0, 0, -1), (0, 1, 0))", M, rx));
    EXPECT_TRUE(reads("[(1, 0, 0), (0, 0, \u22121), (0, 1, 0)]", M, rx));
    EXPECT_TRUE(reads("\\begin{bmatrix} 1 & 0 & 0 \\\\ 0 & 0 & -1 \\\\ 0 & 1 & 0 \\end{bmatrix}", M, rx));
    EXPECT_TRUE(reads("R = \\begin{pmatrix} 1 & 0 & 0 \\\\ 0 & 0 & -1 \\\\ 0 & 1 & 0 \\\\ \\end{pmatrix}", M, rx));
    EXPECT_TRUE(reads("\\left[\\begin{matrix} 1 & 0 & 0 \\\\ 0 & 0 & -1 \\\\ 0 & 1 & 0 \\end{matrix}\\right]", M, rx));
    const Number r3h = root(3, Rational(1, 2));
    EXPECT_TRUE(reads("[[1/2, -sqrt(3)/2, 0], [sqrt(3)/2, 1/2, 0], [0, 0, 1]]", M, {h, -r3h, 0, r3h, h, 0, 0, 0, 1}));
}

// ---- angles ----

TEST(AnswerReaderAngle, DegreesWithOrWithoutTheirUnit) {
    const auto A = AnswerShape::Angle;
    const Number deg = frac(659, 10);
    for (const char* text : {"65.9", "65.9\u00B0", "65.9 deg", "65.9 degrees", "65.9^\\circ", "65.9^{\\circ}",
                             "\u03B8 \u2248 65.9\u00B0", "\u03B8 = 65.9"}) {
        EXPECT_TRUE(reads(text, A, {deg})) << text;
        EXPECT_FALSE(read(text, A).radians) << text;
    }
    EXPECT_TRUE(reads("65.90\u00B0", A, {deg}));
    EXPECT_EQ(figures(read("65.90\u00B0", A))[0], 4);
    EXPECT_TRUE(reads("135", A, {135}));
    EXPECT_TRUE(reads("-60\u00B0", A, {-60}));
    // The dot product written as an angle is kept exact, for the angle.no_acos mistake.
    EXPECT_TRUE(reads("1/sqrt(6)", A, {root(6, Rational(1, 6))}));
}

TEST(AnswerReaderAngle, RadiansAreConvertedToDegreesAndRemembered) {
    const auto A = AnswerShape::Angle;
    const StudentAnswer a = read("1.15 rad", A);
    ASSERT_EQ(a.values.size(), 1U);
    EXPECT_TRUE(a.radians);
    EXPECT_NEAR(a.values[0].value.to_double(), 1.15 * 180 / std::numbers::pi, 1e-12);
    EXPECT_EQ(figures(a)[0], 3);
    EXPECT_EQ(places(a)[0], 2);
    EXPECT_TRUE(read("1.15 radians", A).radians);
    EXPECT_TRUE(reads("pi/2", A, {90}));
    EXPECT_TRUE(read("pi/2", A).radians);
    EXPECT_TRUE(reads("3\u03C0/4 rad", A, {135}));
    EXPECT_TRUE(reads("\\frac{\\pi}{2}", A, {90}));
    // Radians without a unit are just a number (of degrees): the mistake detector knows them by value.
    EXPECT_TRUE(reads("1.15", A, {frac(115, 100)}));
    EXPECT_FALSE(read("1.15", A).radians);
}

// ---- parts ----

TEST(AnswerReaderParts, RealPartAndVectorPart) {
    const auto P = AnswerShape::Parts;
    const std::vector<Number> v{5, 3, 1, 7};
    for (const char* text : {"5, (3, 1, 7)", "a = 5, v = (3, 1, 7)", "[5, (3, 1, 7)]", "5; (3, 1, 7)", "5 and (3, 1, 7)",
                             "a = 5 and v = <3, 1, 7>", "a = 5, v = 3i + j + 7k", "real part = 5, vector part = (3, 1, 7)",
                             "real part: 5, vector part: (3, 1, 7)",
                             "q = [5, (3, 1, 7)]", "a=5;v=(3,1,7)"}) {
        EXPECT_TRUE(reads(text, P, v)) << text;
    }
    EXPECT_TRUE(reads("-1/2, (0, \u221A2/2, -1)", P, {frac(-1, 2), 0, r2h, -1}));
}

// ---- shapes a mistake can name ----

TEST(AnswerReaderShapes, AnotherShapeIsReadOnlyWhenAskedFor) {
    const std::vector<AnswerShape> also{AnswerShape::Quaternion};
    const ReadAnswer r = read_answer("[4, 3, 4, 7]", AnswerShape::Scalar, also);
    ASSERT_TRUE(std::holds_alternative<StudentAnswer>(r));
    const auto& a = std::get<StudentAnswer>(r);
    EXPECT_EQ(a.shape, AnswerShape::Quaternion);
    EXPECT_EQ(a.numbers(), (std::vector<Number>{4, 3, 4, 7}));
    // The expected shape wins when the text reads as it.
    const ReadAnswer s = read_answer("6", AnswerShape::Scalar, also);
    ASSERT_TRUE(std::holds_alternative<StudentAnswer>(s));
    EXPECT_EQ(std::get<StudentAnswer>(s).shape, AnswerShape::Scalar);
    EXPECT_TRUE(invalid("[4, 3, 4, 7]", AnswerShape::Scalar, "expected a number such as 14; this reads as a quaternion", 0));
}

// ---- what cannot be read ----

TEST(AnswerReaderInvalid, EmptyAnswers) {
    EXPECT_TRUE(invalid("", AnswerShape::Quaternion, "empty answer: expected a quaternion such as [1, 2, 3, 4]", 0));
    EXPECT_TRUE(invalid("   ", AnswerShape::Scalar, "empty answer: expected a number", 3));
    EXPECT_TRUE(invalid("q = ", AnswerShape::Quaternion, "expected a quaternion such as [1, 2, 3, 4] after '='", 3));
    EXPECT_TRUE(invalid("\u03B8 \u2248", AnswerShape::Angle, "expected an angle such as 65.9\u00B0 after '\u2248'", 6));
    EXPECT_TRUE(invalid("", AnswerShape::Parts, "empty answer: expected the real part and the vector part", 0));
    EXPECT_TRUE(invalid("[ ]", AnswerShape::Quaternion, "expected a number, found ']'", 2));
}

TEST(AnswerReaderInvalid, WrongShapesSayWhatTheyReadAs) {
    EXPECT_TRUE(invalid("[1, 2, 3]", AnswerShape::Quaternion, "expected a quaternion such as [1, 2, 3, 4]; this reads as a vector", 0));
    EXPECT_TRUE(invalid("q = (1, 2, 3)", AnswerShape::Quaternion, "this reads as a vector", 4));
    EXPECT_TRUE(invalid("5", AnswerShape::Quaternion, "this reads as a number", 0));
    EXPECT_TRUE(invalid("[[1,0,0],[0,1,0],[0,0,1]]", AnswerShape::Quaternion, "this reads as a matrix", 0));
    EXPECT_TRUE(invalid("(1, 2, 3, 4)", AnswerShape::Vector, "expected a vector such as (1, 2, 3); this reads as a quaternion", 0));
    EXPECT_TRUE(invalid("[0, (1, 2, 3)]", AnswerShape::Vector, "this reads as a quaternion written as [a, (x, y, z)]", 0));
    EXPECT_TRUE(invalid("1 + 2i", AnswerShape::Vector, "this reads as a quaternion", 0));
    EXPECT_TRUE(invalid("(1, 2, 3)", AnswerShape::Scalar, "expected a number such as 14; this reads as a vector", 0));
    EXPECT_TRUE(invalid("3i", AnswerShape::Scalar, "this reads as a quaternion", 0));
    EXPECT_TRUE(invalid("[1, 2, 3, 4]", AnswerShape::Angle, "expected an angle such as 65.9\u00B0; this reads as a quaternion", 0));
    EXPECT_TRUE(invalid("(1, 2, 3)", AnswerShape::Matrix, "expected a matrix such as [[1, 0, 0], [0, 1, 0], [0, 0, 1]]; this reads as a vector", 0));
    EXPECT_TRUE(invalid("[1,0,0,0,1,0,0,0,1]", AnswerShape::Matrix, "write it row by row, [[a, b, c], [d, e, f], [g, h, i]]", 0));
    EXPECT_TRUE(invalid("65.9\u00B0", AnswerShape::Scalar, "an angle unit does not belong here", 4));
    EXPECT_TRUE(invalid("[1, 2, 3, 4] rad", AnswerShape::Quaternion, "an angle unit does not belong here", 13));
}

TEST(AnswerReaderInvalid, WrongCountsPointAtTheFirstExtraComponentOrTheClosingBracket) {
    EXPECT_TRUE(invalid("[1, 2, 3, 4, 5]", AnswerShape::Quaternion, "a quaternion has 4 components, found 5", 13));
    EXPECT_TRUE(invalid("[1, 2]", AnswerShape::Quaternion, "a quaternion has 4 components, found 2 (or write [a, (x, y, z)])", 5));
    EXPECT_TRUE(invalid("[1, (2, 3)]", AnswerShape::Quaternion, "a vector part has 3 components, found 2", 9));
    EXPECT_TRUE(invalid("(1, 2)", AnswerShape::Vector, "a vector has 3 components, found 2", 5));
    EXPECT_TRUE(invalid("<1, 2, 3, 4, 5>", AnswerShape::Vector, "a vector has 3 components, found 5", 10));
    EXPECT_TRUE(invalid("[[1,0,0],[0,1,0]]", AnswerShape::Matrix, "a matrix has 3 rows, found 2", 16));
    EXPECT_TRUE(invalid("[[1,0,0],[0,1],[0,0,1]]", AnswerShape::Matrix, "row 2 of the matrix has 3 entries, found 2", 13));
    EXPECT_TRUE(invalid("[[1,0,0],0,[0,0,1]]", AnswerShape::Matrix, "each row of the matrix is a list of 3 entries", 9));
    EXPECT_TRUE(invalid("1, 2, 3, 4", AnswerShape::Quaternion, "expected a quaternion such as [1, 2, 3, 4]: put the components in brackets", 1));
    EXPECT_TRUE(invalid("1, 2", AnswerShape::Scalar, "found more than one value", 1));
}

TEST(AnswerReaderInvalid, SyntaxErrorsShowWhereAndWhat) {
    const auto Q = AnswerShape::Quaternion;
    EXPECT_TRUE(invalid("[1, 2, 3, 4", Q, "expected ']' to close the bracket", 11));
    EXPECT_TRUE(invalid("[1, 2 3, 4]", Q, "expected ',' or ']' after a component", 6));
    EXPECT_TRUE(invalid("<1, 2, 3)", AnswerShape::Vector, "expected ',' or '>' after a component", 8));
    EXPECT_TRUE(invalid("[1, 2, $, 4]", Q, "unexpected character '$'", 7));
    EXPECT_TRUE(invalid("[1, 2i, 3, 4]", Q, "i, j and k cannot be used inside brackets", 4));
    EXPECT_TRUE(invalid("2i + 3i", Q, "the unit i appears more than once", 6));
    EXPECT_TRUE(invalid("[1, 2, 3, 4] [1, 2, 3, 4]", Q, "unexpected text after the answer", 13));
    EXPECT_TRUE(invalid("1/0", AnswerShape::Scalar, "division by zero", 1));
    EXPECT_TRUE(invalid("sqrt(-2)", AnswerShape::Scalar, "sqrt of a negative number", 0));
    EXPECT_TRUE(invalid("2^x", AnswerShape::Scalar, "expected a number, found 'x'", 2));
    EXPECT_TRUE(invalid("q = [1, 2, 3, x]", Q, "expected a number, found 'x'", 14));
    EXPECT_TRUE(invalid("65.9 km", AnswerShape::Angle, "unexpected text after the answer", 5));
    EXPECT_TRUE(invalid("\u03C0/2\u00B0", AnswerShape::Angle, "an angle written with \u03C0 is in radians, not degrees", 4));
    EXPECT_TRUE(invalid("\\begin{bmatrix} 1 & 0 \\end{pmatrix}", AnswerShape::Matrix, "expected \\end{bmatrix}", 22));
    EXPECT_TRUE(invalid("\\begin{array} 1 \\end{array}", AnswerShape::Matrix, "unknown LaTeX environment 'array'", 7));
    EXPECT_TRUE(invalid("\\begin{bmatrix} 1 & 0", AnswerShape::Matrix, "expected \\end{bmatrix} to close the matrix", 21));
}

TEST(AnswerReaderInvalid, PartsNeedARealPartAndAVectorPart) {
    const auto P = AnswerShape::Parts;
    EXPECT_TRUE(invalid("5", P, "expected the real part and the vector part, such as 5, (3, 1, 7); this reads as a number", 0));
    EXPECT_TRUE(invalid("[5, 3, 1, 7]", P, "this reads as a quaternion", 0));
    EXPECT_TRUE(invalid("5, 3, 1, 7", P, "put the vector part in parentheses", 4));
    EXPECT_TRUE(invalid("(3, 1, 7), 5", P, "expected the real part, a number such as 5; this reads as a vector", 0));
    EXPECT_TRUE(invalid("5, 7", P, "expected the vector part, a vector such as (3, 1, 7); this reads as a number", 3));
    EXPECT_TRUE(invalid("5,", P, "expected the vector part", 2));
    EXPECT_TRUE(invalid("a = 5, v = (3, 1)", P, "a vector part has 3 components, found 2", 16));
    EXPECT_TRUE(invalid("a = 5, v = (3, 1, 7", P, "expected ')' to close the bracket", 19));
}

TEST(AnswerReaderInvalid, DeepNestingIsRefusedNotOverflowed) {
    EXPECT_TRUE(invalid(std::string(10000, '['), AnswerShape::Quaternion, "the expression is nested too deeply", 200));
    EXPECT_TRUE(invalid(std::string(10000, '('), AnswerShape::Scalar, "the expression is nested too deeply", 199));
    // Longer than an answer may be: refused before it is read.
    EXPECT_TRUE(invalid(std::string(100000, '['), AnswerShape::Quaternion, "the answer is longer than 10000 bytes", 10000));
}

TEST(AnswerReaderInvalid, AnAnswerLongerThanTheLimitIsNotRead) {
    const std::string at_limit = "[4, 3, 4, 7" + std::string(max_answer_length - 12, ' ') + "]";
    ASSERT_EQ(at_limit.size(), max_answer_length);
    EXPECT_TRUE(reads(at_limit, AnswerShape::Quaternion, {4, 3, 4, 7}));
    EXPECT_TRUE(invalid(" " + at_limit, AnswerShape::Quaternion, "the answer is longer than 10000 bytes", 10000));
}

TEST(AnswerReaderInvalid, NothingAStudentTypesThrows) {
    // Random strings over the characters answers are made of: each is read or refused.
    const std::string alphabet = "0123456789.,;=+-*/()[]<>{}ijkpqr \\^_&";
    std::mt19937_64 rng(7);
    for (int n = 0; n < 3000; ++n) {
        std::string text;
        const auto length = static_cast<std::size_t>(rng() % 14);
        for (std::size_t i = 0; i < length; ++i) text += alphabet[rng() % alphabet.size()];
        for (const AnswerShape shape : {AnswerShape::Scalar, AnswerShape::Angle, AnswerShape::Quaternion,
                                        AnswerShape::Vector, AnswerShape::Matrix, AnswerShape::Parts}) {
            EXPECT_NO_THROW((void)read_answer(text, shape)) << text;
            const ReadAnswer r = read_answer(text, shape);
            if (const auto* bad = std::get_if<InvalidAnswer>(&r)) {
                EXPECT_FALSE(bad->message.empty()) << text;
                EXPECT_LE(bad->position, text.size()) << text;
            }
        }
    }
}

// ---- the parser underneath ----

TEST(ParseWrittenAnswer, ListsItemsUnitsAndPositions) {
    const WrittenAnswer a = parse_written_answer("[1, (2, 0.50, k)]");
    ASSERT_TRUE(a.item.is_list);
    EXPECT_EQ(a.item.bracket, WrittenBracket::Square);
    ASSERT_EQ(a.item.items.size(), 2U);
    EXPECT_EQ(a.item.items[1].bracket, WrittenBracket::Round);
    EXPECT_EQ(a.item.items[1].begin, 4U);
    EXPECT_EQ(a.item.items[1].end, 16U);
    const WrittenItem& half = a.item.items[1].items[1];
    EXPECT_EQ(half.parts[0], Exact(Rational(1, 2)));
    ASSERT_TRUE(half.literals[0].has_value());
    EXPECT_EQ(half.literals[0]->significant_figures, 2);

    const WrittenAnswer b = parse_written_answer("90 deg");
    EXPECT_EQ(b.unit, WrittenAngleUnit::Degrees);
    EXPECT_EQ(b.unit_position, 3U);
    const WrittenAnswer c = parse_written_answer("2 - 0.5j");
    EXPECT_TRUE(c.item.has_unit);
    EXPECT_EQ(c.item.parts[2], Exact(Rational(-1, 2)));
    EXPECT_TRUE(c.item.literals[2].has_value());
}

TEST(ParseTokens, MatrixEnvironmentTokens) {
    const auto tokens = tokenize("\\begin{bmatrix} 1 & 2 \\\\ 3 \\end{bmatrix}");
    std::vector<TokenKind> kinds;
    for (const auto& t : tokens) kinds.push_back(t.kind);
    const std::vector<TokenKind> expected{TokenKind::Command,   TokenKind::LeftBrace, TokenKind::Word,      TokenKind::RightBrace,
                                          TokenKind::Number,    TokenKind::Ampersand, TokenKind::Number,    TokenKind::RowBreak,
                                          TokenKind::Number,    TokenKind::Command,   TokenKind::LeftBrace, TokenKind::Word,
                                          TokenKind::RightBrace, TokenKind::End};
    EXPECT_EQ(kinds, expected);
    EXPECT_EQ(tokens[0].text, "begin");
    EXPECT_EQ(tokens[7].begin, 22U);
    EXPECT_EQ(tokens[7].end, 24U);
}

// ---- the forms students write beyond plain numbers (issue 15, deliverable 3): functions
// and powers, decimal commas, MATLAB-style and space-separated lists, the exponential
// form, the pure quaternion [0, x, y, z] for a vector, and axis words in solve operands ----

namespace {

constexpr AnswerShape kQ = AnswerShape::Quaternion;
constexpr AnswerShape kV = AnswerShape::Vector;
constexpr AnswerShape kS = AnswerShape::Scalar;
constexpr AnswerShape kA = AnswerShape::Angle;
constexpr AnswerShape kM = AnswerShape::Matrix;

Number approx(double x) { return Number::approximate(x); }

const Number cos15 = Exact::sqrt_of(6, Rational(1, 4)) + Exact::sqrt_of(2, Rational(1, 4)); // (√6 + √2)/4
const Number sin15 = Exact::sqrt_of(6, Rational(1, 4)) - Exact::sqrt_of(2, Rational(1, 4)); // (√6 − √2)/4

} // namespace

// ---- functions ----

TEST(AnswerForms, CosAndSinAtMultiplesOf15DegreesAreExact) {
    EXPECT_TRUE(reads("cos(15°)", kS, {cos15}));
    EXPECT_TRUE(reads("cos(15 deg)", kS, {cos15}));
    EXPECT_TRUE(reads("cos(15)", kS, {cos15}));        // a bare argument is degrees
    EXPECT_TRUE(reads("cos 15°", kS, {cos15}));
    EXPECT_TRUE(reads("cos(pi/12)", kS, {cos15}));     // with π: radians
    EXPECT_TRUE(reads("\\cos(\\pi/12)", kS, {cos15}));
    EXPECT_TRUE(reads("sin(15°)", kS, {sin15}));
    EXPECT_TRUE(reads("sin(45/2°)", kS, {approx(std::sin(22.5 * std::numbers::pi / 180))}));
    EXPECT_TRUE(reads("tan(60°)", kS, {root(3)}));
    EXPECT_TRUE(reads("tan(45)", kS, {1}));
    EXPECT_TRUE(reads("2cos(60°)", kS, {1}));
    EXPECT_TRUE(reads("sin(30°)·3/√14", kS, {Exact::sqrt_of(14, Rational(3, 28))}));
    // As the solver computes them.
    EXPECT_EQ(read("cos(15°)", kS).values[0].value, Number(*exact_cos(Rational(15))));
    EXPECT_TRUE(reads("\\arccos(1/2)", kA, {60}));
    EXPECT_TRUE(reads("\\exp(\\pi/4 k)", kQ, {root(2, Rational(1, 2)), 0, 0, root(2, Rational(1, 2))}));
    std::vector<TokenKind> kinds;
    for (const auto& t : tokenize("2^2;")) kinds.push_back(t.kind);
    EXPECT_EQ(kinds, (std::vector<TokenKind>{TokenKind::Number, TokenKind::Power, TokenKind::Number, TokenKind::Semicolon,
                                             TokenKind::End}));
}

TEST(AnswerForms, FunctionsAwayFromSpecialAnglesAreDecimals) {
    EXPECT_TRUE(reads("cos(22.5°)", kS, {approx(std::cos(22.5 * std::numbers::pi / 180))}));
    EXPECT_TRUE(reads("cos(1.2 rad)", kS, {approx(std::cos(1.2))}));
    EXPECT_TRUE(reads("tan(10)", kS, {approx(std::tan(10 * std::numbers::pi / 180))}));
    EXPECT_TRUE(reads("sqrt(2 + sqrt(2))/2", kS, {approx(std::cos(22.5 * std::numbers::pi / 180))}));
    // A nested root that denests stays exact: √(2 + √3)/2 = cos 15°.
    EXPECT_TRUE(reads("sqrt(2 + sqrt(3))/2", kS, {cos15}));
}

TEST(AnswerForms, InverseFunctionsGiveAnglesInAnAngleAnswer) {
    EXPECT_TRUE(reads("acos(0.5)", kA, {60}));
    EXPECT_TRUE(reads("arccos(1/2)", kA, {60}));
    EXPECT_TRUE(reads("cos^-1(0.5)", kA, {60}));
    EXPECT_TRUE(reads("cos^{-1}(1/2)", kA, {60}));
    EXPECT_TRUE(reads("2acos(√3/2)", kA, {60}));
    EXPECT_TRUE(reads("asin(1/2)", kA, {30}));
    EXPECT_TRUE(reads("atan(1)", kA, {45}));
    EXPECT_TRUE(reads("atan(-√3)", kA, {-60}));
    EXPECT_TRUE(reads("acos(0.3)", kA, {approx(std::acos(0.3) * 180 / std::numbers::pi)}));
    // Not radians: an angle from acos is the angle itself.
    EXPECT_FALSE(read("acos(0.5)", kA).radians);
    EXPECT_TRUE(read("pi/3", kA).radians);
    // In a number, acos gives radians; inside cos, the angle: cos(acos(x)/2) is exact.
    EXPECT_TRUE(reads("acos(0)", kS, {approx(std::numbers::pi / 2)}));
    EXPECT_TRUE(reads("cos(acos(1/2)/2)", kS, {root(3, Rational(1, 2))}));
}

TEST(AnswerForms, PowersWithRationalExponents) {
    EXPECT_TRUE(reads("2^(-1/2)", kS, {root(2, Rational(1, 2))}));
    EXPECT_EQ(read("2^(-1/2)", kS).values[0].value, root(2, Rational(1, 2)));
    EXPECT_TRUE(reads("(√2)^2", kS, {2}));
    EXPECT_TRUE(reads("3^2", kS, {9}));
    EXPECT_TRUE(reads("-3^2", kS, {-9}));
    EXPECT_TRUE(reads("2^3^2", kS, {512}));
    EXPECT_TRUE(reads("2^{1/2}", kS, {root(2)}));
    EXPECT_TRUE(reads("(1/3)^-1", kS, {3}));
    EXPECT_TRUE(reads("2^(1/3)", kS, {approx(std::cbrt(2.0))}));
    EXPECT_TRUE(reads("[cos(30°)^2, 0, 0, 1/4]", kQ, {frac(3, 4), 0, 0, frac(1, 4)}));
}

TEST(AnswerForms, FunctionErrorsShowWhere) {
    EXPECT_TRUE(invalid("2^i", kS, "only a rational exponent", 2));
    EXPECT_TRUE(invalid("2^pi", kS, "only a rational exponent", 2));
    EXPECT_TRUE(invalid("0^-1", kS, "0 to a negative power", 1));
    EXPECT_TRUE(invalid("acos(2)", kA, "acos is undefined outside [-1, 1]", 0));
    EXPECT_TRUE(invalid("cos(pi/4 deg)", kS, "an angle written with \u03C0 is in radians, not degrees", 9));
    EXPECT_TRUE(invalid("cos pi/4", kS, "write the argument of cos in parentheses", 4));
    EXPECT_TRUE(invalid("cos(15°", kS, "expected ')' to close the argument of cos", 8));
    EXPECT_TRUE(invalid("tan(90)", kS, "tan is undefined there", 0));
    EXPECT_TRUE(invalid("sqrt(-2)", kS, "sqrt of a negative number", 0));
    EXPECT_TRUE(invalid("[cos(15°), 0, 0, foo]", kQ, "expected a number, found 'foo'", 18));
    // Outside answers (solve operands), powers and functions are still not read.
    try {
        (void)parse_number("2^2");
        ADD_FAILURE() << "2^2 was read";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "powers (^) are not supported");
        EXPECT_EQ(e.position(), 1U);
    }
}

// ---- decimal commas, MATLAB-style and space-separated lists ----

TEST(AnswerForms, DecimalCommasWithSemicolons) {
    EXPECT_TRUE(reads("[0,707; 0,707; 0; 0]", kQ, {frac(707, 1000), frac(707, 1000), 0, 0}));
    EXPECT_TRUE(reads("(1,5; 2; 0,25)", kV, {frac(3, 2), 2, frac(1, 4)}));
    EXPECT_TRUE(reads("[1,5; 2,5; 3,5]", kV, {frac(3, 2), frac(5, 2), frac(7, 2)}));
    const StudentAnswer a = read("[0,7071; 0; 0; -0,7071]", kQ);
    ASSERT_EQ(a.values.size(), 4U);
    ASSERT_TRUE(a.values[0].digits.has_value());
    EXPECT_TRUE(a.values[0].digits->decimal);
    EXPECT_EQ(a.values[0].digits->significant_figures, 4);
    EXPECT_EQ(a.values[0].digits->decimal_places, 4);
    // Commas without ';' separate, as before.
    EXPECT_TRUE(reads("[0, 707, 0, 0]", kQ, {0, 707, 0, 0}));
    EXPECT_TRUE(invalid("[0, 707; 0; 0]", kQ, "',' is a decimal comma", 2));
}

TEST(AnswerForms, MatlabAndSpaceSeparatedLists) {
    EXPECT_TRUE(reads("[1 2 3 4]", kQ, {1, 2, 3, 4}));
    EXPECT_TRUE(reads("(1 2 3)", kV, {1, 2, 3}));
    EXPECT_TRUE(reads("[1 -2 3]", kV, {1, -2, 3}));   // MATLAB: a sign after a space starts a component
    EXPECT_TRUE(invalid("[1 - 2 3]", kV, "a vector has 3 components, found 2", 8));
    EXPECT_TRUE(invalid("[1-2 3]", kV, "a vector has 3 components, found 2", 6));
    EXPECT_TRUE(reads("[(1 - 2) 3 4]", kV, {-1, 3, 4}));
    EXPECT_TRUE(reads("[√2/2 0 0 √2/2]", kQ, {root(2, Rational(1, 2)), 0, 0, root(2, Rational(1, 2))}));
    EXPECT_TRUE(reads("[cos(15°) 0 0 sin(15°)]", kQ, {cos15, 0, 0, sin15}));
    const std::vector<Number> m{1, 2, 3, 4, 5, 6, 7, 8, 9};
    EXPECT_TRUE(reads("[1, 2, 3; 4, 5, 6; 7, 8, 9]", kM, m));
    EXPECT_TRUE(reads("[1 2 3; 4 5 6; 7 8 9]", kM, m));
    EXPECT_TRUE(reads("[0,5 0 0; 0 1 0; 0 0 1]", kM, {frac(1, 2), 0, 0, 0, 1, 0, 0, 0, 1}));
    EXPECT_TRUE(invalid("[1 2 3; 4 5 6]", kM, "a matrix has 3 rows, found 2", 13));
    // With commas, white space does not separate: 2 √3 is 2√3, and [1, 2 3, 4] is an error.
    EXPECT_TRUE(reads("[2 √3, 0, 0, 0]", kQ, {root(3, 2), 0, 0, 0}));
    EXPECT_TRUE(invalid("[1, 2 3, 4]", kQ, "expected ',' or ']' after a component", 6));
    // A parenthesis of one sum is still a group.
    EXPECT_TRUE(reads("(1 + 2 √3)/4", kS, {Number(Rational(1, 4)) + root(3, Rational(1, 2))}));
}

// ---- the exponential form ----

TEST(AnswerForms, TheExponentialFormOfAPureQuaternion) {
    const Number half_root2 = root(2, Rational(1, 2));
    EXPECT_TRUE(reads("e^(pi/4 k)", kQ, {half_root2, 0, 0, half_root2}));
    EXPECT_TRUE(reads("exp(πk/4)", kQ, {half_root2, 0, 0, half_root2}));
    EXPECT_TRUE(reads("e^((pi/4)(1/3 i + 2/3 j + 2/3 k))", kQ,
                      {half_root2, root(2, Rational(1, 6)), root(2, Rational(1, 3)), root(2, Rational(1, 3))}));
    EXPECT_TRUE(reads("exp((pi/4)(i + j)/sqrt(2))", kQ, {half_root2, frac(1, 2), frac(1, 2), 0}));
    EXPECT_TRUE(reads("e^{\\pi/6 i}", kQ, {root(3, Rational(1, 2)), frac(1, 2), 0, 0}));
    EXPECT_TRUE(reads("e^(0.3 k)", kQ, {approx(std::cos(0.3)), 0, 0, approx(std::sin(0.3))}));
    // |u| = π/8: no exact cosine, decimals.
    EXPECT_TRUE(reads("e^(pi/8 j)", kQ, {approx(std::cos(std::numbers::pi / 8)), 0, approx(std::sin(std::numbers::pi / 8)), 0}));
    EXPECT_TRUE(invalid("e^(1 + k)", kQ, "the exponent of e must be a pure quaternion", 2));
    EXPECT_TRUE(invalid("e^(pi/4 k", kQ, "expected ')' to close the parenthesis", 9));
}

// ---- [0, x, y, z] for a vector ----

TEST(AnswerForms, APureQuaternionIsAVectorWithANote) {
    const StudentAnswer a = read("[0, 1, 2, 3]", kV);
    EXPECT_TRUE(a.as_pure_quaternion);
    EXPECT_EQ(a.numbers(), (std::vector<Number>{1, 2, 3}));
    EXPECT_FALSE(read("(1, 2, 3)", kV).as_pure_quaternion);
    EXPECT_TRUE(invalid("[1, 1, 2, 3]", kV, "expected a vector such as (1, 2, 3); this reads as a quaternion", 0));

    Problem p;
    p.kind = Kind::Rotate;
    p.quaternions = {Quaternion{Exact::sqrt_of(2, Rational(1, 2)), 0, 0, Exact::sqrt_of(2, Rational(1, 2))}};
    p.vector = Vec3{1, 0, 0};
    const Solution s = solve(p); // 90° about z: (1, 0, 0) → (0, 1, 0)
    const CheckResult r = check_answer(s, "[0, 0, 1, 0]", default_check_policy(Kind::Rotate));
    EXPECT_EQ(r.verdict, Verdict::Correct);
    EXPECT_NE(std::find(r.notes.begin(), r.notes.end(), "vector_as_pure_quaternion"), r.notes.end());
    const auto keys = all_note_keys();
    EXPECT_NE(std::find(keys.begin(), keys.end(), "vector_as_pure_quaternion"), keys.end());
}

// ---- axis words in solve operands ----

TEST(AnswerForms, AxisWordsAreVectorOperands) {
    const Problem x = read_problem(Kind::Rotation, {"x-axis", "90"});
    ASSERT_TRUE(x.axis);
    EXPECT_EQ(*x.axis, (Vec3{1, 0, 0}));
    EXPECT_EQ(*read_problem(Kind::Rotation, {"Y-axis", "90"}).axis, (Vec3{0, 1, 0}));
    EXPECT_EQ(*read_problem(Kind::Rotation, {"k", "90"}).axis, (Vec3{0, 0, 1}));
    const Problem r = read_problem(Kind::Rotate, {"z-axis", "90", "i"});
    EXPECT_EQ(*r.vector, (Vec3{1, 0, 0}));
    EXPECT_EQ(solve(r).answer.values, (std::vector<Number>{0, 1, 0}));
    EXPECT_THROW(read_problem(Kind::Rotation, {"w-axis", "90"}), InputError);
}
