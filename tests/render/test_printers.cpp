#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/model/expr.hpp"
#include "qtutor/core/math/number.hpp"
#include "qtutor/core/math/rational.hpp"
#include "qtutor/render/print/expr_printer.hpp"

using namespace qtutor;

namespace {

// Builders in the chapter's vocabulary, so each test reads like the example it types out.
Expr n(std::int64_t v) { return ex::num(Number(v)); }
Expr r(std::int64_t p, std::int64_t q) { return ex::num(Number(Rational(p, q))); }
Number surd(std::int64_t radicand, Rational coefficient = 1) { return Exact::sqrt_of(radicand, coefficient); }
Expr root_num(std::int64_t radicand, Rational coefficient = 1, NumberForm form = NumberForm::Textbook) {
    return ex::num(surd(radicand, coefficient), form);
}
Expr q(std::string sub = {}) { return ex::sym("q", Decoration::None, std::move(sub)); }
Expr vec(std::string base, std::string sub = {}) { return ex::sym(std::move(base), Decoration::Vec, std::move(sub)); }
Expr sq(Expr base) { return ex::power(std::move(base), n(2)); }
Expr par(Expr e) { return ex::paren(std::move(e)); }
Expr times(Expr a, Expr b) { return ex::product({std::move(a), std::move(b)}); }

std::string uni(const Expr& e, const PrintOptions& o = {}) { return print(e, Syntax::Unicode, o); }
std::string tex(const Expr& e, const PrintOptions& o = {}) { return print(e, Syntax::Latex, o); }
std::string ascii(const Expr& e, const PrintOptions& o = {}) { return print(e, Syntax::Ascii, o); }

} // namespace

TEST(PrintNumber, SumOfRootsOverCommonDenominatorInChapterOrder) {
    const Number cos15 = surd(6, Rational(1, 4)) + surd(2, Rational(1, 4));
    EXPECT_EQ(print_number(cos15, NumberForm::Textbook, Syntax::Unicode), "(√6 + √2)/4");
    EXPECT_EQ(print_number(cos15, NumberForm::Textbook, Syntax::Latex), "\\frac{\\sqrt{6} + \\sqrt{2}}{4}");
    EXPECT_EQ(print_number(cos15, NumberForm::Textbook, Syntax::Ascii), "(sqrt(6) + sqrt(2))/4");

    const Number rational_first = Number(Rational(1, 2)) + surd(3, Rational(1, 4));
    EXPECT_EQ(print_number(rational_first, NumberForm::Textbook, Syntax::Unicode), "(2 + √3)/4");
}

TEST(PrintNumber, NegativeSumsLeadWithAPositiveTermOrTakeTheSignInFront) {
    const Number sin_minus15 = surd(2, Rational(1, 4)) - surd(6, Rational(1, 4));
    EXPECT_EQ(print_number(sin_minus15, NumberForm::Textbook, Syntax::Unicode), "(√2 − √6)/4");
    EXPECT_EQ(print_number(sin_minus15, NumberForm::Textbook, Syntax::Latex), "\\frac{\\sqrt{2} - \\sqrt{6}}{4}");

    const Number all_negative = -(surd(6, Rational(1, 4)) + surd(2, Rational(1, 4)));
    EXPECT_EQ(print_number(all_negative, NumberForm::Textbook, Syntax::Unicode), "−(√6 + √2)/4");
    EXPECT_EQ(print_number(all_negative, NumberForm::Textbook, Syntax::Latex), "-\\frac{\\sqrt{6} + \\sqrt{2}}{4}");
    EXPECT_EQ(print_number(all_negative, NumberForm::Textbook, Syntax::Ascii), "-(sqrt(6) + sqrt(2))/4");

    EXPECT_EQ(print_number(surd(2) - Number(2), NumberForm::Textbook, Syntax::Unicode), "√2 − 2");
    EXPECT_EQ(print_number(Number(2) + surd(3), NumberForm::Textbook, Syntax::Unicode), "2 + √3");
    EXPECT_EQ(print_number(-(Number(2) + surd(3)), NumberForm::Textbook, Syntax::Unicode), "−2 − √3");
}

TEST(PrintNumber, FractionsAndSingleSurdsInTextbookForm) {
    EXPECT_EQ(print_number(Rational(-1, 3), NumberForm::Textbook, Syntax::Unicode), "−1/3");
    EXPECT_EQ(print_number(Rational(-1, 3), NumberForm::Textbook, Syntax::Ascii), "-1/3");
    EXPECT_EQ(print_number(Rational(-1, 3), NumberForm::Textbook, Syntax::Latex), "-\\frac{1}{3}");
    EXPECT_EQ(print_number(Rational(2, -10), NumberForm::Textbook, Syntax::Unicode), "−1/5");
    EXPECT_EQ(print_number(14, NumberForm::Textbook, Syntax::Unicode), "14");
    EXPECT_EQ(print_number(-3, NumberForm::Textbook, Syntax::Unicode), "−3");
    EXPECT_EQ(print_number(0, NumberForm::Textbook, Syntax::Latex), "0");

    EXPECT_EQ(print_number(surd(2, Rational(1, 2)), NumberForm::Textbook, Syntax::Unicode), "√2/2");
    EXPECT_EQ(print_number(surd(2, Rational(1, 2)), NumberForm::Textbook, Syntax::Latex), "\\frac{\\sqrt{2}}{2}");
    EXPECT_EQ(print_number(surd(2, Rational(3, 4)), NumberForm::Textbook, Syntax::Unicode), "3√2/4");
    EXPECT_EQ(print_number(surd(2, Rational(3, 4)), NumberForm::Textbook, Syntax::Latex), "\\frac{3\\sqrt{2}}{4}");
    EXPECT_EQ(print_number(surd(2, Rational(3, 4)), NumberForm::Textbook, Syntax::Ascii), "3*sqrt(2)/4");
    EXPECT_EQ(print_number(surd(12), NumberForm::Textbook, Syntax::Unicode), "2√3");
    EXPECT_EQ(print_number(surd(12), NumberForm::Textbook, Syntax::Latex), "2\\sqrt{3}");
    EXPECT_EQ(print_number(surd(8), NumberForm::Textbook, Syntax::Ascii), "2*sqrt(2)");
    EXPECT_EQ(print_number(-surd(3), NumberForm::Textbook, Syntax::Unicode), "−√3");
    EXPECT_EQ(print_number(surd(6, Rational(-1, 2)), NumberForm::Textbook, Syntax::Unicode), "−√6/2");
}

TEST(PrintNumber, RootInDenominatorIsTheChaptersFormUnlessRationalized) {
    const Number one_over_root7 = surd(7, Rational(1, 7));
    EXPECT_EQ(print_number(one_over_root7, NumberForm::RootInDenominator, Syntax::Unicode), "1/√7");
    EXPECT_EQ(print_number(one_over_root7, NumberForm::RootInDenominator, Syntax::Latex), "\\frac{1}{\\sqrt{7}}");
    EXPECT_EQ(print_number(one_over_root7, NumberForm::RootInDenominator, Syntax::Ascii), "1/sqrt(7)");
    EXPECT_EQ(print_number(-one_over_root7, NumberForm::RootInDenominator, Syntax::Unicode), "−1/√7");

    PrintOptions rationalized;
    rationalized.rationalize = true;
    EXPECT_EQ(print_number(one_over_root7, NumberForm::RootInDenominator, Syntax::Unicode, rationalized), "√7/7");
    EXPECT_EQ(print_number(one_over_root7, NumberForm::RootInDenominator, Syntax::Latex, rationalized), "\\frac{\\sqrt{7}}{7}");

    const Number half_over_root6 = surd(6, Rational(1, 12)); // 1/(2√6)
    EXPECT_EQ(print_number(half_over_root6, NumberForm::RootInDenominator, Syntax::Unicode), "1/(2√6)");
    EXPECT_EQ(print_number(half_over_root6, NumberForm::RootInDenominator, Syntax::Latex), "\\frac{1}{2\\sqrt{6}}");
    EXPECT_EQ(print_number(half_over_root6, NumberForm::RootInDenominator, Syntax::Ascii), "1/(2*sqrt(6))");
    EXPECT_EQ(print_number(surd(6, Rational(1, 9)), NumberForm::RootInDenominator, Syntax::Unicode), "2/(3√6)");
    EXPECT_EQ(print_number(surd(6, Rational(1, 9)), NumberForm::RootInDenominator, Syntax::Latex), "\\frac{2}{3\\sqrt{6}}");

    // Nothing to move below the line: the textbook form.
    EXPECT_EQ(print_number(Rational(1, 3), NumberForm::RootInDenominator, Syntax::Unicode), "1/3");
    EXPECT_EQ(print_number(surd(6, Rational(1, 4)) + surd(2, Rational(1, 4)), NumberForm::RootInDenominator, Syntax::Unicode),
              "(√6 + √2)/4");
}

TEST(PrintNumber, ApproximationsAreFixedDecimalsWithoutNegativeZero) {
    EXPECT_EQ(print_number(Number::approximate(0.3), NumberForm::Textbook, Syntax::Unicode), "0.3000");
    EXPECT_EQ(print_number(Number::approximate(-0.923879532), NumberForm::Textbook, Syntax::Unicode), "−0.9239");
    EXPECT_EQ(print_number(Number::approximate(-0.923879532), NumberForm::Textbook, Syntax::Latex), "-0.9239");
    EXPECT_EQ(print_number(Number::approximate(-0.00001), NumberForm::Textbook, Syntax::Unicode), "0.0000");
    PrintOptions two;
    two.decimals = 2;
    EXPECT_EQ(print_number(Number::approximate(2.71828), NumberForm::Textbook, Syntax::Ascii, two), "2.72");
}

TEST(PrintDegrees, ApproximateAnglesUseTwoPlacesAndExactOnesStayExact) {
    const Expr approx = ex::degrees(ex::num(Number::approximate(65.905157447889)));
    EXPECT_EQ(uni(approx), "65.91°");
    EXPECT_EQ(tex(approx), "65.91^{\\circ}");
    EXPECT_EQ(ascii(approx), "65.91 deg");
    EXPECT_EQ(uni(ex::degrees(n(45))), "45°");
    EXPECT_EQ(tex(ex::degrees(n(45))), "45^{\\circ}");
    EXPECT_EQ(uni(ex::degrees(r(45, 2))), "22.5°");
    EXPECT_EQ(uni(ex::degrees(r(100, 3))), "(100/3)°");
    EXPECT_EQ(uni(ex::degrees(n(-30))), "−30°");
}

TEST(PrintChapter, NormOfAQuaternion) {
    // Example 2.1: N(q) = 1² + 0² + 2² + (−3)² = 1 + 0 + 4 + 9 = 14
    const Expr e = ex::equals({ex::apply(Function::N, q()), ex::sum({sq(n(1)), sq(n(0)), sq(n(2)), sq(n(-3))}),
                               ex::sum({n(1), n(0), n(4), n(9)}), n(14)});
    EXPECT_EQ(uni(e), "N(q) = 1² + 0² + 2² + (−3)² = 1 + 0 + 4 + 9 = 14");
    EXPECT_EQ(ascii(e), "N(q) = 1^2 + 0^2 + 2^2 + (-3)^2 = 1 + 0 + 4 + 9 = 14");
    EXPECT_EQ(tex(e), "N(q) = \\allowbreak 1^{2} + 0^{2} + 2^{2} + (-3)^{2} = \\allowbreak 1 + 0 + 4 + 9 = \\allowbreak 14");
    PrintOptions no_breaks;
    no_breaks.latex_breaks = false;
    EXPECT_EQ(tex(e, no_breaks), "N(q) = 1^{2} + 0^{2} + 2^{2} + (-3)^{2} = 1 + 0 + 4 + 9 = 14");
}

TEST(PrintChapter, LengthWithRootOfTheNorm) {
    // Example 2.2: L(q) = √N(q) = √3
    const Expr e = ex::equals({ex::apply(Function::L, q()), ex::sqrt(ex::apply(Function::N, q())), ex::sqrt(n(3))});
    EXPECT_EQ(uni(e), "L(q) = √N(q) = √3");
    EXPECT_EQ(ascii(e), "L(q) = sqrt(N(q)) = sqrt(3)");
    EXPECT_EQ(tex(e), "L(q) = \\allowbreak \\sqrt{N(q)} = \\allowbreak \\sqrt{3}");
    EXPECT_EQ(uni(ex::sqrt(ex::sum({sq(n(2)), sq(n(1))}))), "√(2² + 1²)");
}

TEST(PrintChapter, NormalizeDividesByTheLength) {
    // Example 2.5: qₙ = q/√N(q) = q/L(q) = q/√7 = [1/√7, 1/√7, 2/√7, −1/√7]
    const auto rid = [](Rational c) { return root_num(7, c, NumberForm::RootInDenominator); };
    const Expr e = ex::equals({q("n"), ex::frac(q(), ex::sqrt(ex::apply(Function::N, q()))),
                               ex::frac(q(), ex::apply(Function::L, q())), ex::frac(q(), ex::sqrt(n(7))),
                               ex::quaternion({rid(Rational(1, 7)), rid(Rational(1, 7)), rid(Rational(2, 7)), rid(Rational(-1, 7))})});
    EXPECT_EQ(uni(e), "qₙ = q/√N(q) = q/L(q) = q/√7 = [1/√7, 1/√7, 2/√7, −1/√7]");
    EXPECT_EQ(ascii(e), "q_n = q/sqrt(N(q)) = q/L(q) = q/sqrt(7) = [1/sqrt(7), 1/sqrt(7), 2/sqrt(7), -1/sqrt(7)]");
    EXPECT_EQ(tex(e), "q_{n} = \\allowbreak \\frac{q}{\\sqrt{N(q)}} = \\allowbreak \\frac{q}{L(q)} = \\allowbreak "
                      "\\frac{q}{\\sqrt{7}} = \\allowbreak [\\frac{1}{\\sqrt{7}}, \\frac{1}{\\sqrt{7}}, \\frac{2}{\\sqrt{7}}, "
                      "-\\frac{1}{\\sqrt{7}}]");
    PrintOptions rationalized;
    rationalized.rationalize = true;
    EXPECT_EQ(uni(ex::quaternion({rid(Rational(1, 7)), rid(Rational(-2, 7))}), rationalized), "[√7/7, −2√7/7]");
}

TEST(PrintChapter, InverseKeepsTheUnreducedFractionWithTheSignInFront) {
    // Example 4.2: q⁻¹ = q̃/N(q) = q̃/10 = [1/10, −2/10, −2/10, −1/10] = [1/10, −1/5, −1/5, −1/10]
    const Expr inverse = ex::sym("q", Decoration::None, "", "-1");
    const Expr conj = ex::sym("q", Decoration::Tilde);
    const auto tenth = [](std::int64_t k) { return ex::frac(n(k), n(10)); };
    const Expr e = ex::equals({inverse, ex::frac(conj, ex::apply(Function::N, q())), ex::frac(conj, n(10)),
                               ex::quaternion({tenth(1), tenth(-2), tenth(-2), tenth(-1)}),
                               ex::quaternion({r(1, 10), r(-1, 5), r(-1, 5), r(-1, 10)})});
    EXPECT_EQ(uni(e), "q⁻¹ = q\u0303/N(q) = q\u0303/10 = [1/10, −2/10, −2/10, −1/10] = [1/10, −1/5, −1/5, −1/10]");
    EXPECT_EQ(ascii(e), "q^-1 = q~/N(q) = q~/10 = [1/10, -2/10, -2/10, -1/10] = [1/10, -1/5, -1/5, -1/10]");
    EXPECT_EQ(tex(e), "q^{-1} = \\allowbreak \\frac{\\tilde{q}}{N(q)} = \\allowbreak \\frac{\\tilde{q}}{10} = \\allowbreak "
                      "[\\frac{1}{10}, -\\frac{2}{10}, -\\frac{2}{10}, -\\frac{1}{10}] = \\allowbreak "
                      "[\\frac{1}{10}, -\\frac{1}{5}, -\\frac{1}{5}, -\\frac{1}{10}]");
    EXPECT_EQ(uni(tenth(-2)), "−2/10");
    EXPECT_EQ(tex(tenth(-2)), "-\\frac{2}{10}");
}

TEST(PrintChapter, DotProductWithParenthesizedFactors) {
    // Example 5.a.1: q₁ • q₂ = [2, 1, 0, −1] • [3, 1, −2, 1] = (2)(3) + (1)(1) + (0)(−2) + (−1)(1) = 6
    const Expr e = ex::equals({ex::product({q("1"), q("2")}, ProductStyle::Bullet),
                               ex::product({ex::quaternion({n(2), n(1), n(0), n(-1)}), ex::quaternion({n(3), n(1), n(-2), n(1)})},
                                           ProductStyle::Bullet),
                               ex::sum({times(par(n(2)), par(n(3))), times(par(n(1)), par(n(1))), times(par(n(0)), n(-2)),
                                        times(par(n(-1)), par(n(1)))}),
                               n(6)});
    EXPECT_EQ(uni(e), "q₁ • q₂ = [2, 1, 0, −1] • [3, 1, −2, 1] = (2)(3) + (1)(1) + (0)(−2) + (−1)(1) = 6");
    EXPECT_EQ(ascii(e), "q_1 . q_2 = [2, 1, 0, -1] . [3, 1, -2, 1] = (2)(3) + (1)(1) + (0)(-2) + (-1)(1) = 6");
    EXPECT_EQ(tex(e), "q_{1} \\bullet q_{2} = \\allowbreak [2, 1, 0, -1] \\bullet [3, 1, -2, 1] = \\allowbreak "
                      "(2)(3) + (1)(1) + (0)(-2) + (-1)(1) = \\allowbreak 6");
}

TEST(PrintChapter, DotProductOfRootsInTheDenominator) {
    // Example 7.1: 1/√6 + 1/(2√6) − 1/(2√6) = 1/√6
    const auto rid = [](Rational c) { return root_num(6, c, NumberForm::RootInDenominator); };
    const Expr e = ex::equals({ex::sum({rid(Rational(1, 6)), rid(Rational(1, 12)), rid(Rational(-1, 12))}), rid(Rational(1, 6))});
    EXPECT_EQ(uni(e), "1/√6 + 1/(2√6) − 1/(2√6) = 1/√6");
    EXPECT_EQ(tex(e), "\\frac{1}{\\sqrt{6}} + \\frac{1}{2\\sqrt{6}} - \\frac{1}{2\\sqrt{6}} = \\allowbreak \\frac{1}{\\sqrt{6}}");
}

TEST(PrintChapter, LinearCombinationSubtractsAProductWithNegativeCoefficient) {
    // Example 5.b.2: 3q₁ − 2q₂ = 3[2, 1, 0, −1] − 2[3, 1, −2, 1] = [0, 1, 4, −5]
    const Expr e = ex::equals({ex::sum({times(n(3), q("1")), times(n(-2), q("2"))}),
                               ex::sum({times(n(3), ex::quaternion({n(2), n(1), n(0), n(-1)})),
                                        times(n(-2), ex::quaternion({n(3), n(1), n(-2), n(1)}))}),
                               ex::quaternion({n(0), n(1), n(4), n(-5)})});
    EXPECT_EQ(uni(e), "3q₁ − 2q₂ = 3[2, 1, 0, −1] − 2[3, 1, −2, 1] = [0, 1, 4, −5]");
    EXPECT_EQ(tex(e), "3q_{1} - 2q_{2} = \\allowbreak 3[2, 1, 0, -1] - 2[3, 1, -2, 1] = \\allowbreak [0, 1, 4, -5]");
}

TEST(PrintChapter, HamiltonProductFormula) {
    // Section 5.c: q₁q₂ = [a₁a₂ − v⃗₁ • v⃗₂, a₁v⃗₂ + a₂v⃗₁ + v⃗₁ × v⃗₂]
    const Expr a1 = ex::sym("a", Decoration::None, "1");
    const Expr a2 = ex::sym("a", Decoration::None, "2");
    const Expr v1 = vec("v", "1");
    const Expr v2 = vec("v", "2");
    const Expr e = ex::equals(
        {ex::product({q("1"), q("2")}),
         ex::quaternion({ex::sum({times(a1, a2), ex::neg(ex::product({v1, v2}, ProductStyle::Bullet))}),
                         ex::sum({times(a1, v2), times(a2, v1), ex::product({v1, v2}, ProductStyle::Cross)})})});
    EXPECT_EQ(uni(e), "q₁q₂ = [a₁a₂ − v\u20D7₁ • v\u20D7₂, a₁v\u20D7₂ + a₂v\u20D7₁ + v\u20D7₁ × v\u20D7₂]");
    EXPECT_EQ(ascii(e), "q_1 q_2 = [a_1 a_2 - v_1 . v_2, a_1 v_2 + a_2 v_1 + v_1 x v_2]");
    EXPECT_EQ(tex(e), "q_{1}q_{2} = \\allowbreak [a_{1}a_{2} - \\vec{v}_{1} \\bullet \\vec{v}_{2}, "
                      "a_{1}\\vec{v}_{2} + a_{2}\\vec{v}_{1} + \\vec{v}_{1} \\times \\vec{v}_{2}]");
}

TEST(PrintChapter, ScaledVectorsInAList) {
    // Example 5.c.1: 3v⃗₁ = 3(1, 0, 1) = (3, 0, 3), 2v⃗₂ = 2(1, 2, 1) = (2, 4, 2)
    const Expr e = ex::list({ex::equals({times(n(3), vec("v", "1")), times(n(3), ex::vector({n(1), n(0), n(1)})),
                                         ex::vector({n(3), n(0), n(3)})}),
                             ex::equals({times(n(2), vec("v", "2")), times(n(2), ex::vector({n(1), n(2), n(1)})),
                                         ex::vector({n(2), n(4), n(2)})})});
    EXPECT_EQ(uni(e), "3v\u20D7₁ = 3(1, 0, 1) = (3, 0, 3), 2v\u20D7₂ = 2(1, 2, 1) = (2, 4, 2)");
    EXPECT_EQ(tex(e), "3\\vec{v}_{1} = \\allowbreak 3(1, 0, 1) = \\allowbreak (3, 0, 3), \\allowbreak "
                      "2\\vec{v}_{2} = \\allowbreak 2(1, 2, 1) = \\allowbreak (2, 4, 2)");
    // Inside brackets nothing breaks.
    EXPECT_EQ(tex(ex::quaternion({ex::equals({n(1), n(1)}), n(2)})), "[1 = 1, 2]");
}

TEST(PrintChapter, CrossProductByTheIjkDeterminant) {
    const Expr i = vec("i");
    const Expr j = vec("j");
    const Expr k = vec("k");
    const Expr det = ex::determinant(3, 3, {i, j, k, n(1), n(0), n(1), n(1), n(2), n(1)}, true);
    EXPECT_EQ(uni(det), "|i\u20D7 j\u20D7 k\u20D7; 1 0 1; 1 2 1; + − +|");
    EXPECT_EQ(ascii(det), "|i j k; 1 0 1; 1 2 1; + - +|");
    EXPECT_EQ(tex(det), "\\begin{vmatrix} \\vec{i} & \\vec{j} & \\vec{k} \\\\ 1 & 0 & 1 \\\\ 1 & 2 & 1 \\\\ + & - & + \\end{vmatrix}");

    const auto minor = [](std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d) {
        return ex::determinant(2, 2, {n(a), n(b), n(c), n(d)});
    };
    const Expr cofactors = ex::sum({times(minor(0, 1, 2, 1), i), ex::neg(times(minor(1, 1, 1, 1), j)), times(minor(1, 0, 1, 2), k)});
    EXPECT_EQ(uni(cofactors), "|0 1; 2 1|i\u20D7 − |1 1; 1 1|j\u20D7 + |1 0; 1 2|k\u20D7");
    EXPECT_EQ(tex(cofactors), "\\begin{vmatrix} 0 & 1 \\\\ 2 & 1 \\end{vmatrix}\\vec{i} - "
                              "\\begin{vmatrix} 1 & 1 \\\\ 1 & 1 \\end{vmatrix}\\vec{j} + "
                              "\\begin{vmatrix} 1 & 0 \\\\ 1 & 2 \\end{vmatrix}\\vec{k}");

    // (0 − 2)i⃗ − (1 − 1)j⃗ + (2 − 0)k⃗ = −2i⃗ + 2k⃗ = (−2, 0, 2)
    const Expr e = ex::equals({ex::sum({times(ex::sum({n(0), n(-2)}), i), ex::neg(times(ex::sum({n(1), n(-1)}), j)),
                                        times(ex::sum({n(2), ex::neg(n(0))}), k)}),
                               ex::sum({times(n(-2), i), times(n(2), k)}), ex::vector({n(-2), n(0), n(2)})});
    EXPECT_EQ(uni(e), "(0 − 2)i\u20D7 − (1 − 1)j\u20D7 + (2 − 0)k\u20D7 = −2i\u20D7 + 2k\u20D7 = (−2, 0, 2)");
    EXPECT_EQ(ascii(e), "(0 - 2)i - (1 - 1)j + (2 - 0)k = -2i + 2k = (-2, 0, 2)");
    EXPECT_EQ(tex(e), "(0 - 2)\\vec{i} - (1 - 1)\\vec{j} + (2 - 0)\\vec{k} = \\allowbreak -2\\vec{i} + 2\\vec{k} = \\allowbreak (-2, 0, 2)");

    // Example 5.c.2: i⃗ + 5j⃗ − 2k⃗
    EXPECT_EQ(uni(ex::sum({i, times(n(5), j), times(n(-2), k)})), "i\u20D7 + 5j\u20D7 − 2k\u20D7");
}

TEST(PrintChapter, RotationQuaternionFromAxisAndAngle) {
    const Expr vhat = ex::sym("v", Decoration::Hat);
    const Expr theta = ex::sym("theta");
    // v̂ = v⃗/‖v⃗‖ = (1, 0, 1)/√2 = (1/√2, 0, 1/√2)
    const Expr rid = root_num(2, Rational(1, 2), NumberForm::RootInDenominator);
    const Expr axis = ex::equals({vhat, ex::frac(vec("v"), ex::norm(vec("v"))), ex::frac(ex::vector({n(1), n(0), n(1)}), ex::sqrt(n(2))),
                                  ex::vector({rid, n(0), rid})});
    EXPECT_EQ(uni(axis), "v\u0302 = v\u20D7/‖v\u20D7‖ = (1, 0, 1)/√2 = (1/√2, 0, 1/√2)");
    EXPECT_EQ(tex(axis), "\\hat{v} = \\allowbreak \\frac{\\vec{v}}{\\|\\vec{v}\\|} = \\allowbreak \\frac{(1, 0, 1)}{\\sqrt{2}} = "
                         "\\allowbreak (\\frac{1}{\\sqrt{2}}, 0, \\frac{1}{\\sqrt{2}})");
    EXPECT_EQ(ascii(axis), "v^ = v/||v|| = (1, 0, 1)/sqrt(2) = (1/sqrt(2), 0, 1/sqrt(2))");

    // θ/2 = 45° ⇒ sin(θ/2) = cos(θ/2) = √2/2
    const Expr half = ex::frac(theta, n(2));
    const Expr angles = ex::chain({half, ex::degrees(n(45)), ex::apply(Function::Sin, half), ex::apply(Function::Cos, half),
                                   root_num(2, Rational(1, 2))},
                                  {Relation::Equals, Relation::Implies, Relation::Equals, Relation::Equals});
    EXPECT_EQ(uni(angles), "θ/2 = 45° ⇒ sin(θ/2) = cos(θ/2) = √2/2");
    EXPECT_EQ(ascii(angles), "theta/2 = 45 deg => sin(theta/2) = cos(theta/2) = sqrt(2)/2");
    EXPECT_EQ(tex(angles), "\\frac{\\theta}{2} = \\allowbreak 45^{\\circ} \\Rightarrow \\allowbreak \\sin(\\frac{\\theta}{2}) = "
                           "\\allowbreak \\cos(\\frac{\\theta}{2}) = \\allowbreak \\frac{\\sqrt{2}}{2}");

    // q = [cos(45°), v̂ sin(45°)] = [√2/2, (√2/2)(1/√2, 0, 1/√2)] = [√2/2, 1/2, 0, 1/2]
    const Expr c = root_num(2, Rational(1, 2));
    const Expr e = ex::equals({q(), ex::quaternion({ex::apply(Function::Cos, ex::degrees(n(45))), times(vhat, ex::apply(Function::Sin, ex::degrees(n(45))))}),
                               ex::quaternion({c, times(c, ex::vector({rid, n(0), rid}))}),
                               ex::quaternion({c, r(1, 2), n(0), r(1, 2)})});
    EXPECT_EQ(uni(e), "q = [cos(45°), v\u0302 sin(45°)] = [√2/2, (√2/2)(1/√2, 0, 1/√2)] = [√2/2, 1/2, 0, 1/2]");
    EXPECT_EQ(tex(e), "q = \\allowbreak [\\cos(45^{\\circ}), \\hat{v}\\sin(45^{\\circ})] = \\allowbreak "
                      "[\\frac{\\sqrt{2}}{2}, \\frac{\\sqrt{2}}{2}(\\frac{1}{\\sqrt{2}}, 0, \\frac{1}{\\sqrt{2}})] = \\allowbreak "
                      "[\\frac{\\sqrt{2}}{2}, \\frac{1}{2}, 0, \\frac{1}{2}]");
    EXPECT_EQ(ascii(e), "q = [cos(45 deg), v^ sin(45 deg)] = [sqrt(2)/2, (sqrt(2)/2)(1/sqrt(2), 0, 1/sqrt(2))] = [sqrt(2)/2, 1/2, 0, 1/2]");

    // Example 6.2: [√3/2, (1/2)v̂] and a leading negative fraction keeps its sign outside.
    EXPECT_EQ(uni(ex::quaternion({root_num(3, Rational(1, 2)), times(r(1, 2), vhat)})), "[√3/2, (1/2)v\u0302]");
    EXPECT_EQ(uni(times(r(-1, 2), vhat)), "−(1/2)v\u0302");
    EXPECT_EQ(uni(ex::sum({n(1), times(r(-1, 2), vhat)})), "1 − (1/2)v\u0302");
    EXPECT_EQ(tex(ex::quaternion({root_num(3, Rational(1, 2)), times(r(1, 2), vhat)})), "[\\frac{\\sqrt{3}}{2}, \\frac{1}{2}\\hat{v}]");
}

TEST(PrintChapter, AngleBetweenQuaternionsIsApproximate) {
    // Example 7.1: θ = cos⁻¹(q₁ • q₂) = cos⁻¹(1/√6) ≈ 65.91°
    const Expr e = ex::chain({ex::sym("theta"), ex::apply(Function::Acos, ex::product({q("1"), q("2")}, ProductStyle::Bullet)),
                              ex::apply(Function::Acos, root_num(6, Rational(1, 6), NumberForm::RootInDenominator)),
                              ex::degrees(ex::num(Number::approximate(65.905157447889)))},
                             {Relation::Equals, Relation::Equals, Relation::Approx});
    EXPECT_EQ(uni(e), "θ = cos⁻¹(q₁ • q₂) = cos⁻¹(1/√6) ≈ 65.91°");
    EXPECT_EQ(ascii(e), "theta = cos^-1(q_1 . q_2) = cos^-1(1/sqrt(6)) ~= 65.91 deg");
    EXPECT_EQ(tex(e), "\\theta = \\allowbreak \\cos^{-1}(q_{1} \\bullet q_{2}) = \\allowbreak \\cos^{-1}(\\frac{1}{\\sqrt{6}}) "
                      "\\approx \\allowbreak 65.91^{\\circ}");
}

TEST(PrintChapter, ExponentialForm) {
    // Section 8: q = e^((θ/2)v̂) = e^((π/4)v̂)
    const Expr vhat = ex::sym("v", Decoration::Hat);
    const Expr e = ex::equals({q(), ex::apply(Function::Exp, times(ex::frac(ex::sym("theta"), n(2)), vhat)),
                               ex::apply(Function::Exp, times(ex::frac(ex::sym("pi"), n(4)), vhat))});
    EXPECT_EQ(uni(e), "q = e^((θ/2)v\u0302) = e^((π/4)v\u0302)");
    EXPECT_EQ(ascii(e), "q = e^((theta/2)v^) = e^((pi/4)v^)");
    EXPECT_EQ(tex(e), "q = \\allowbreak e^{\\frac{\\theta}{2}\\hat{v}} = \\allowbreak e^{\\frac{\\pi}{4}\\hat{v}}");
}

TEST(PrintChapter, RodriguesFormulaAndMatrices) {
    // R = I + sin(θ) · Skew(v̂) + (1 − cos(θ)) · Skew²… written as Skew(v̂)²
    const Expr theta = ex::sym("theta");
    const Expr skew = ex::apply(Function::Skew, ex::sym("v", Decoration::Hat));
    const Expr e = ex::equals({ex::sym("R"), ex::sum({ex::sym("I"), ex::product({ex::apply(Function::Sin, theta), skew}, ProductStyle::Dot),
                                                      ex::product({ex::sum({n(1), ex::neg(ex::apply(Function::Cos, theta))}), sq(skew)},
                                                                  ProductStyle::Dot)})});
    EXPECT_EQ(uni(e), "R = I + sin(θ) · Skew(v\u0302) + (1 − cos(θ)) · Skew(v\u0302)²");
    EXPECT_EQ(ascii(e), "R = I + sin(theta) * Skew(v^) + (1 - cos(theta)) * Skew(v^)^2");
    EXPECT_EQ(tex(e), "R = \\allowbreak I + \\sin(\\theta) \\cdot \\operatorname{Skew}(\\hat{v}) + "
                      "(1 - \\cos(\\theta)) \\cdot \\operatorname{Skew}(\\hat{v})^{2}");

    const Expr identity = ex::matrix(3, 3, {n(1), n(0), n(0), n(0), n(1), n(0), n(0), n(0), n(1)});
    EXPECT_EQ(uni(identity), "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]");
    EXPECT_EQ(tex(identity), "\\begin{bmatrix} 1 & 0 & 0 \\\\ 0 & 1 & 0 \\\\ 0 & 0 & 1 \\end{bmatrix}");
    const Expr y = ex::sym("y");
    const Expr entry = ex::sum({n(1), ex::neg(times(n(2), sq(y))), ex::neg(times(n(2), sq(ex::sym("z"))))});
    EXPECT_EQ(uni(entry), "1 − 2y² − 2z²");
    EXPECT_EQ(ascii(entry), "1 - 2y^2 - 2z^2");
    EXPECT_EQ(uni(ex::determinant(2, 2, {entry, n(0), n(0), n(1)})), "|(1 − 2y² − 2z²) 0; 0 1|");
}

TEST(PrintParentheses, ByPrecedenceWhereCorrectnessNeedsThem) {
    const Expr a = ex::sym("a");
    const Expr b = ex::sym("b");
    EXPECT_EQ(uni(sq(ex::frac(n(1), n(2)))), "(1/2)²");
    EXPECT_EQ(tex(sq(ex::frac(n(1), n(2)))), "(\\frac{1}{2})^{2}");
    EXPECT_EQ(uni(sq(r(1, 2))), "(1/2)²");
    EXPECT_EQ(uni(sq(root_num(2))), "(√2)²");
    EXPECT_EQ(tex(sq(n(-3))), "(-3)^{2}");
    EXPECT_EQ(uni(ex::power(sq(a), n(3))), "(a²)³");
    EXPECT_EQ(uni(times(a, ex::sum({b, n(1)}))), "a(b + 1)");
    EXPECT_EQ(tex(times(a, ex::sum({b, n(1)}))), "a(b + 1)");
    EXPECT_EQ(uni(ex::neg(ex::sum({a, b}))), "−(a + b)");
    EXPECT_EQ(uni(ex::neg(n(-3))), "−(−3)");
    EXPECT_EQ(uni(ex::sum({a, ex::neg(n(-3))})), "a − (−3)");
    EXPECT_EQ(uni(ex::sum({a, ex::neg(ex::sum({a, b}))})), "a − (a + b)");
    EXPECT_EQ(uni(times(a, n(-2))), "a(−2)");
    EXPECT_EQ(uni(ex::product({a, ex::neg(b)}, ProductStyle::Dot)), "a · (−b)");
    EXPECT_EQ(uni(ex::product({a, ex::product({a, b}, ProductStyle::Cross)}, ProductStyle::Dot)), "a · (a × b)");
    EXPECT_EQ(uni(times(par(n(2)), par(n(3)))), "(2)(3)");
    EXPECT_EQ(uni(par(a)), "(a)");
    EXPECT_EQ(uni(times(n(2), n(3))), "2 3");
    EXPECT_EQ(tex(times(n(2), n(3))), "2\\,3");
    EXPECT_EQ(uni(times(n(2), ex::sqrt(n(3)))), "2√3");
    EXPECT_EQ(uni(times(ex::sqrt(n(3)), a)), "(√3)a");
    EXPECT_EQ(uni(times(root_num(3, 2), a)), "(2√3)a");
}

TEST(PrintParentheses, FractionsParenthesizeCompoundParts) {
    const Expr a = ex::sym("a");
    const Expr tree = ex::frac(ex::sum({ex::sqrt(n(6)), ex::sqrt(n(2))}), n(4));
    EXPECT_EQ(uni(tree), "(√6 + √2)/4");
    EXPECT_EQ(tex(tree), "\\frac{\\sqrt{6} + \\sqrt{2}}{4}");
    EXPECT_EQ(ascii(tree), "(sqrt(6) + sqrt(2))/4");
    EXPECT_EQ(uni(ex::frac(n(1), times(n(2), ex::sqrt(n(6))))), "1/(2√6)");
    EXPECT_EQ(uni(ex::frac(q(), ex::apply(Function::L, q()))), "q/L(q)");
    EXPECT_EQ(uni(ex::frac(ex::frac(a, n(2)), n(3))), "(a/2)/3");
    EXPECT_EQ(uni(ex::frac(n(1), n(-3))), "1/(−3)");
    EXPECT_EQ(uni(ex::frac(ex::neg(ex::sum({a, n(1)})), n(2))), "−(a + 1)/2");
    EXPECT_EQ(tex(ex::frac(ex::neg(ex::sum({a, n(1)})), n(2))), "-\\frac{a + 1}{2}");
    EXPECT_EQ(uni(ex::power(a, ex::frac(n(1), n(2)))), "a^(1/2)");
    EXPECT_EQ(tex(ex::power(a, ex::frac(n(1), n(2)))), "a^{\\frac{1}{2}}");
}

TEST(PrintSymbols, GreekDecorationsAndScripts) {
    EXPECT_EQ(uni(ex::sym("theta")), "θ");
    EXPECT_EQ(uni(ex::sym("phi")), "φ");
    EXPECT_EQ(tex(ex::sym("alpha")), "\\alpha");
    EXPECT_EQ(ascii(ex::sym("beta")), "beta");
    EXPECT_EQ(uni(ex::sym("omega")), "omega");
    EXPECT_EQ(uni(ex::sym("v", Decoration::Vec, "1")), "v\u20D7₁");
    EXPECT_EQ(tex(ex::sym("v", Decoration::Vec, "1")), "\\vec{v}_{1}");
    EXPECT_EQ(ascii(ex::sym("v", Decoration::Vec, "1")), "v_1");
    EXPECT_EQ(uni(ex::sym("q", Decoration::Tilde, "2")), "q\u0303₂");
    EXPECT_EQ(tex(ex::sym("q", Decoration::Tilde, "2")), "\\tilde{q}_{2}");
    EXPECT_EQ(ascii(ex::sym("q", Decoration::Tilde, "2")), "q~_2");
    EXPECT_EQ(uni(ex::sym("q", Decoration::None, "v'")), "q_v'");
    EXPECT_EQ(tex(ex::sym("q", Decoration::None, "v'")), "q_{v'}");
    EXPECT_EQ(uni(ex::sym("q", Decoration::None, "1", "-1")), "q₁⁻¹");
    EXPECT_EQ(uni(ex::sym("R", Decoration::None, "", "T")), "Rᵀ");
    EXPECT_EQ(uni(ex::sym("x", Decoration::None, "", "ab")), "x^(ab)");
    EXPECT_EQ(ascii(ex::sym("q", Decoration::None, "1", "-1")), "q_1^-1");
    // A control word followed by a letter needs a space in LaTeX.
    EXPECT_EQ(tex(times(ex::sym("pi"), ex::sym("v"))), "\\pi v");
    EXPECT_EQ(uni(times(ex::sym("pi"), ex::sym("v"))), "πv");
}

TEST(PrintOther, NormAbsAndApplications) {
    EXPECT_EQ(uni(ex::norm(vec("v"))), "‖v\u20D7‖");
    EXPECT_EQ(tex(ex::norm(vec("v"))), "\\|\\vec{v}\\|");
    EXPECT_EQ(ascii(ex::norm(vec("v"))), "||v||");
    EXPECT_EQ(uni(ex::abs(n(-2))), "|−2|");
    EXPECT_EQ(tex(ex::abs(n(-2))), "|-2|");
    EXPECT_EQ(uni(ex::apply(Function::Acos, ex::abs(ex::product({q("1"), q("2")}, ProductStyle::Bullet)))), "cos⁻¹(|q₁ • q₂|)");
    EXPECT_EQ(uni(times(n(2), ex::apply(Function::Acos, ex::sym("x")))), "2 cos⁻¹(x)");
    EXPECT_EQ(uni(sq(ex::sym("q", Decoration::None, "", "-1"))), "(q⁻¹)²");
}

TEST(PrintText, WordsBetweenFormulasAndLatexEscaping) {
    const Expr e = ex::product({ex::equals({ex::apply(Function::N, q()), n(3)}), ex::text("and"),
                                ex::equals({ex::apply(Function::L, q()), ex::sqrt(n(3))})});
    EXPECT_EQ(uni(e), "N(q) = 3 and L(q) = √3");
    EXPECT_EQ(ascii(e), "N(q) = 3 and L(q) = sqrt(3)");
    EXPECT_EQ(tex(e), "N(q) = \\allowbreak 3\\text{ and }L(q) = \\allowbreak \\sqrt{3}");

    EXPECT_EQ(tex(ex::text("50% of $x & #y_{z}^~\\")),
              "\\text{ 50\\% of \\$x \\& \\#y\\_\\{z\\}\\textasciicircum{}\\textasciitilde{}\\textbackslash{} }");
    EXPECT_EQ(tex(ex::text("q and −q turn by θ")), "\\text{ q and $-$q turn by $\\theta$ }");
    EXPECT_EQ(uni(ex::text("with")), "with");
}

TEST(PrintSymbols, PrimesSitOnTheLine) {
    const Expr image = ex::sym("u", Decoration::Vec, "", "'");
    EXPECT_EQ(uni(image), "u\u20D7′");
    EXPECT_EQ(ascii(image), "u'");
    EXPECT_EQ(tex(image), "\\vec{u}'");
}

TEST(PrintBlock, MatricesStandAsAlignedBlocksOnTheMiddleRow) {
    const Expr half = r(1, 2);
    const Expr root3 = root_num(3, Rational(1, 2));
    const Expr m = ex::matrix(3, 3, {half, ex::num(-surd(3, Rational(1, 2))), n(0), root3, half, n(0), n(0), n(0), n(1)});
    const std::vector<std::string> lines = print_block(ex::equals({ex::sym("R"), m}), Syntax::Unicode);
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(lines[0], "    ⎡ 1/2  −√3/2  0⎤");
    EXPECT_EQ(lines[1], "R = ⎢√3/2    1/2  0⎥");
    EXPECT_EQ(lines[2], "    ⎣   0      0  1⎦");

    const Expr id2 = ex::matrix(2, 2, {n(1), n(0), n(0), n(1)});
    const std::vector<std::string> sum = print_block(ex::sum({id2, times(r(1, 2), id2)}), Syntax::Ascii);
    ASSERT_EQ(sum.size(), 2u);
    EXPECT_EQ(sum[0], "[1  0] + (1/2)[1  0]");
    EXPECT_EQ(sum[1], "[0  1]        [0  1]");

    const Expr det = ex::determinant(3, 3, {vec("i"), vec("j"), vec("k"), n(1), n(0), n(1), n(1), n(2), n(1)}, true);
    const std::vector<std::string> cross = print_block(ex::equals({ex::product({vec("v", "1"), vec("v", "2")}, ProductStyle::Cross), det}),
                                                       Syntax::Unicode);
    ASSERT_EQ(cross.size(), 4u);
    EXPECT_EQ(cross[0], "          │i\u20D7  j\u20D7  k\u20D7│");
    EXPECT_EQ(cross[1], "v\u20D7₁ × v\u20D7₂ = │1  0  1│");
    EXPECT_EQ(cross[3], "          │+  −  +│");

    // Without matrices, and in LaTeX, one line as print() gives it.
    EXPECT_EQ(print_block(ex::sum({n(1), n(2)}), Syntax::Unicode), std::vector<std::string>{"1 + 2"});
    EXPECT_EQ(print_block(m, Syntax::Latex), std::vector<std::string>{tex(m)});
}

TEST(PrintEveryKind, AllNodeKindsInAllThreeSyntaxes) {
    const Expr a = ex::sym("a");
    const Expr b = ex::sym("b");
    struct Row {
        Expr e;
        std::string unicode, latex, ascii;
    };
    const std::vector<Row> rows{
        {r(-1, 3), "−1/3", "-\\frac{1}{3}", "-1/3"},
        {ex::sym("q", Decoration::Tilde, "1"), "q\u0303₁", "\\tilde{q}_{1}", "q~_1"},
        {ex::text("and"), "and", "\\text{ and }", "and"},
        {ex::quaternion({n(1), n(-2)}), "[1, −2]", "[1, -2]", "[1, -2]"},
        {ex::matrix(2, 2, {n(1), n(0), n(0), n(1)}), "[[1, 0], [0, 1]]", "\\begin{bmatrix} 1 & 0 \\\\ 0 & 1 \\end{bmatrix}", "[[1, 0], [0, 1]]"},
        {ex::determinant(2, 2, {n(1), n(0), n(0), n(1)}), "|1 0; 0 1|", "\\begin{vmatrix} 1 & 0 \\\\ 0 & 1 \\end{vmatrix}", "|1 0; 0 1|"},
        {ex::sum({a, n(-1)}), "a − 1", "a - 1", "a - 1"},
        {ex::neg(a), "−a", "-a", "-a"},
        {ex::product({a, b}), "ab", "ab", "a b"},
        {ex::product({a, b}, ProductStyle::Dot), "a · b", "a \\cdot b", "a * b"},
        {ex::product({a, b}, ProductStyle::Bullet), "a • b", "a \\bullet b", "a . b"},
        {ex::product({a, b}, ProductStyle::Cross), "a × b", "a \\times b", "a x b"},
        {ex::frac(a, n(2)), "a/2", "\\frac{a}{2}", "a/2"},
        {ex::sqrt(a), "√a", "\\sqrt{a}", "sqrt(a)"},
        {ex::power(a, n(2)), "a²", "a^{2}", "a^2"},
        {ex::apply(Function::Cos, a), "cos(a)", "\\cos(a)", "cos(a)"},
        {ex::apply(Function::Sin, a), "sin(a)", "\\sin(a)", "sin(a)"},
        {ex::apply(Function::Acos, a), "cos⁻¹(a)", "\\cos^{-1}(a)", "cos^-1(a)"},
        {ex::apply(Function::N, a), "N(a)", "N(a)", "N(a)"},
        {ex::apply(Function::L, a), "L(a)", "L(a)", "L(a)"},
        {ex::apply(Function::Skew, a), "Skew(a)", "\\operatorname{Skew}(a)", "Skew(a)"},
        {ex::apply(Function::Exp, a), "e^(a)", "e^{a}", "e^(a)"},
        {ex::paren(a), "(a)", "(a)", "(a)"},
        {ex::degrees(n(30)), "30°", "30^{\\circ}", "30 deg"},
        {ex::norm(a), "‖a‖", "\\|a\\|", "||a||"},
        {ex::abs(a), "|a|", "|a|", "|a|"},
        {ex::chain({a, b, a, b, a}, {Relation::Equals, Relation::Approx, Relation::Implies, Relation::Arrow}), "a = b ≈ a ⇒ b → a",
         "a = \\allowbreak b \\approx \\allowbreak a \\Rightarrow \\allowbreak b \\rightarrow \\allowbreak a", "a = b ~= a => b -> a"},
        {ex::list({a, b}), "a, b", "a, \\allowbreak b", "a, b"},
    };
    for (const auto& row : rows) {
        EXPECT_EQ(uni(row.e), row.unicode);
        EXPECT_EQ(tex(row.e), row.latex);
        EXPECT_EQ(ascii(row.e), row.ascii);
    }
}

TEST(PrintErrors, EmptyAndMalformedTrees) {
    EXPECT_EQ(print(Expr(), Syntax::Unicode), "");
    EXPECT_EQ(print(Expr(), Syntax::Latex), "");
    ExprNode broken;
    broken.kind = ExprKind::Fraction;
    broken.children = {n(1)};
    const Expr e(std::make_shared<const ExprNode>(broken));
    EXPECT_THROW(print(e, Syntax::Unicode), std::logic_error);
    EXPECT_THROW(print(e, Syntax::Latex), std::logic_error);
    EXPECT_THROW(print(e, Syntax::Ascii), std::logic_error);
}
