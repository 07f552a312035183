#include "qtutor/core/solve/dot.hpp"

#include <stdexcept>

#include "qtutor/core/solve/answer.hpp"
#include "qtutor/core/solve/names.hpp"

namespace qtutor::solvers {

namespace {

NumberForm form_at(const Forms& forms, std::size_t i) { return i < forms.size() ? forms[i] : NumberForm::Textbook; }

// A product with a factor written 1/√6 keeps that form: 1/(2√6), as in Example 7.1.
bool keeps_root_form(NumberForm fa, NumberForm fb, const Number& term) {
    return (fa == NumberForm::RootInDenominator || fb == NumberForm::RootInDenominator) &&
           root_form(term) == NumberForm::RootInDenominator;
}

} // namespace

NumberForm dot_form(const std::vector<Number>& a, const Forms& fa, const std::vector<Number>& b, const Forms& fb) {
    bool root_terms = false;
    Number value(0);
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
        const Number term = a[i] * b[i];
        value += term;
        if (!term.is_zero() && keeps_root_form(form_at(fa, i), form_at(fb, i), term)) root_terms = true;
    }
    return root_terms ? root_form(value) : NumberForm::Textbook;
}

DotWork dot_chain(const Expr& lhs, const DotOperand& a, const DotOperand& b, bool show_terms) {
    if (a.values.size() != b.values.size()) throw std::logic_error("dot_chain: operands of different sizes");
    std::vector<Expr> products;
    std::vector<Expr> terms;
    Number value(0);
    bool root_terms = false;
    for (std::size_t i = 0; i < a.values.size(); ++i) {
        const NumberForm fa = form_at(a.forms, i);
        const NumberForm fb = form_at(b.forms, i);
        products.push_back(ex::product({paren_num(a.values[i], fa), paren_num(b.values[i], fb)}));
        const Number term = a.values[i] * b.values[i];
        value += term;
        if (term.is_zero()) continue;
        const bool keep_root = keeps_root_form(fa, fb, term);
        root_terms = root_terms || keep_root;
        terms.push_back(ex::num(term, keep_root ? NumberForm::RootInDenominator : NumberForm::Textbook));
    }
    DotWork work;
    work.value = value;
    work.form = root_terms ? root_form(value) : NumberForm::Textbook;
    std::vector<Expr> items{lhs, names::dot(a.literal, b.literal), ex::sum(std::move(products))};
    if (show_terms && terms.size() >= 2) items.push_back(ex::sum(std::move(terms)));
    items.push_back(ex::num(value, work.form));
    work.math = chain(std::move(items));
    return work;
}

Solution solve_dot(const Quaternion& q1, const Quaternion& q2) {
    const Expr lhs = names::dot(names::q("1"), names::q("2"));
    const Forms f1 = guessed_forms(values_of(q1));
    const Forms f2 = guessed_forms(values_of(q2));
    const DotOperand a{quaternion_literal(q1, f1), values_of(q1), f1};
    const DotOperand b{quaternion_literal(q2, f2), values_of(q2), f2};
    const DotWork work = dot_chain(lhs, a, b, false);
    Solution s;
    s.given = ex::list({given_quaternion(names::q("1"), q1), given_quaternion(names::q("2"), q2)});
    s.steps.push_back(step("dot.products", work.math));
    const Number value = dot(q1, q2);
    s.answer = make_answer(AnswerShape::Scalar, {value}, {work.form}, named(lhs, ex::num(value, work.form)));
    return s;
}

} // namespace qtutor::solvers
