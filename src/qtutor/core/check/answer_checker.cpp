#include "qtutor/core/check/answer_checker.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <variant>

#include "qtutor/core/input/answer_reader.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/check/mistakes.hpp"

namespace qtutor {

namespace {

constexpr std::array<std::string_view, 9> notes{{
    "negated_rotation",
    "negated_rotation_refused",
    "given_in_radians",
    "vector_as_pure_quaternion",
    "too_few_significant_figures",
    "zeros_only",
    "mistake_no_credit",
    "axis_not_unit",
    "negated_axis_half_turn",
}};


std::string component_name(AnswerShape shape, std::size_t i) {
    static constexpr std::array<std::string_view, 4> wxyz{{"w", "x", "y", "z"}};
    switch (shape) {
    case AnswerShape::Scalar: return "value";
    case AnswerShape::Angle: return "angle";
    case AnswerShape::Quaternion: return std::string(wxyz.at(i));
    case AnswerShape::Vector: return std::string(wxyz.at(i + 1));
    case AnswerShape::Matrix: return "R[" + std::to_string(i / 3 + 1) + "][" + std::to_string(i % 3 + 1) + "]";
    case AnswerShape::Parts: return i == 0 ? "real part" : "vector part " + std::string(wxyz.at(i));
    case AnswerShape::AxisAngle: return i == 3 ? "angle" : "axis " + std::string(wxyz.at(i + 1));
    }
    return "value";
}

double weight(AnswerShape shape, std::size_t i) {
    const int unit = component_points_unit(shape);
    return static_cast<double>(component_points(shape, i, unit)) / unit;
}

// How one written value compares with one target value.
struct Comparison {
    bool equal = false;
    bool too_few_figures = false; // right at the digits written, but fewer than required
};

// |a − b| ≤ limit, in doubles, with room for the rounding of both.
bool close(double a, double b, double limit) {
    const double slack = 8 * DBL_EPSILON * std::max({1.0, std::fabs(a), std::fabs(b)});
    return std::fabs(a - b) <= limit * (1 + 1e-9) + slack;
}

// 10^n as an exact rational, for |n| ≤ 1000 (else nothing: no answer has such figures).
std::optional<Rational> power_of_ten(int n) {
    if (n < -1000 || n > 1000) return std::nullopt;
    const Integer p = Integer::power_of_ten(n < 0 ? -n : n);
    return n < 0 ? Rational(1, p) : Rational(p);
}

// |value − target| ≤ half a unit in the decimal place `place` (the unit is 10^place),
// exactly when both are exact and the unit fits, in doubles otherwise. `radians`:
// the values are degrees, the unit is in radians.
bool within_half_unit(const Number& value, const Number& target, int place, bool radians) {
    const double half = 0.5 * std::pow(10.0, place);
    if (radians) return close(value.to_double(), target.to_double(), half * 180.0 / std::numbers::pi);
    if (value.is_exact() && target.is_exact()) {
        if (const auto unit = power_of_ten(place)) {
            try {
                return (value.exact() - target.exact()).abs() <= Exact(*unit * Rational(1, 2));
            } catch (const Error&) {
                // too large for exact arithmetic: decide in doubles below
            }
        }
    }
    return close(value.to_double(), target.to_double(), half);
}

// The decimal exponent of the leading digit of a nonzero target: n with 10^n ≤ |t| < 10^(n+1),
// from doubles, then made exact for exact targets (a double near a power of ten can be off by one).
int leading_exponent(const Number& target) {
    int n = static_cast<int>(std::floor(std::log10(std::fabs(target.to_double()))));
    if (!target.is_exact()) return n;
    try {
        const Exact magnitude = target.exact().abs();
        for (int guard = 0; guard < 2; ++guard) {
            const auto low = power_of_ten(n);
            const auto high = power_of_ten(n + 1);
            if (!low || !high) break;
            if (magnitude < Exact(*low)) --n;
            else if (magnitude >= Exact(*high)) ++n;
            else break;
        }
    } catch (const Error&) {
        // too large to compare exactly: keep the estimate from doubles
    }
    return n;
}

// Rule 3's tolerance, the same for every value of one answer: degrees for an angle,
// else half a unit in the decimal place `place`, from the size of the answer's largest
// value (of the value itself for a scalar); no place when all of them are zero.
// A mistake's "angle" may be no angle in degrees at all (a cosine, radians): against
// one, a value must meet both rules, so that 0.707 (the dot product) and 0.785 (radians)
// are told apart although they are within 0.1 of each other.
struct Tolerance {
    bool angle = false;
    double degrees = 0;
    std::optional<int> place;
};

enum class Target { Answer, Mistake };

Tolerance tolerance_of(AnswerShape shape, std::span<const Number> targets, const CheckPolicy& policy, Target target) {
    Tolerance t;
    if (shape == AnswerShape::Angle) {
        t.angle = true;
        t.degrees = policy.angle_degrees;
        if (target == Target::Answer) return t;
    }
    const Number* largest = nullptr;
    for (const auto& v : targets) {
        const double d = std::fabs(v.to_double());
        if (std::isfinite(d) && d > 0 && (!largest || d > std::fabs(largest->to_double()))) largest = &v;
    }
    if (largest) t.place = leading_exponent(*largest) - policy.significant_figures + 1;
    return t;
}

bool within(const Number& value, const Number& target, const Tolerance& t) {
    if (t.angle && !close(value.to_double(), target.to_double(), t.degrees)) return false;
    if (t.angle && !t.place) return true;
    return t.place && within_half_unit(value, target, *t.place, false);
}

Comparison compare(const StudentAnswer& s, std::size_t i, const Number& value, const Number& target, const Tolerance& t,
                   const CheckPolicy& policy) {
    if (value == target) return {true, false};
    if (policy.absolute_tolerance > 0 && close(value.to_double(), target.to_double(), policy.absolute_tolerance)) {
        return {true, false};
    }
    if (within(value, target, t)) return {true, false};
    // An integer or an expression claims an exact value; only a decimal fraction can be
    // rounded too coarsely, and is worth the note when it is the target rounded at its own last digit.
    const std::optional<LiteralDigits>& digits = s.values[i].digits;
    if (!digits || digits->decimal_places == 0) return {false, false};
    return {false, within_half_unit(value, target, -digits->decimal_places, s.radians)};
}

// Each value of the answer (negated first if asked: for axis-angle, the axis only)
// against the targets, an answer of `shape`. An axis-angle answer is a vector and an
// angle, each with its own tolerance.
std::vector<Comparison> compare_all(const StudentAnswer& s, AnswerShape shape, const std::vector<Number>& targets,
                                    const CheckPolicy& policy, bool negate, Target target = Target::Answer) {
    const bool axis_angle = shape == AnswerShape::AxisAngle && targets.size() == 4;
    const std::span<const Number> all(targets);
    const Tolerance t = axis_angle ? tolerance_of(AnswerShape::Vector, all.first(3), policy, target)
                                   : tolerance_of(shape, targets, policy, target);
    const Tolerance angle_t = axis_angle ? tolerance_of(AnswerShape::Angle, all.last(1), policy, target) : t;
    std::vector<Comparison> result;
    for (std::size_t i = 0; i < s.values.size() && i < targets.size(); ++i) {
        const bool is_angle = axis_angle && i == 3;
        const bool negated = negate && !is_angle;
        result.push_back(compare(s, i, negated ? -s.values[i].value : s.values[i].value, targets[i],
                                 is_angle ? angle_t : t, policy));
    }
    result.resize(s.values.size());
    return result;
}

// An axis-angle answer whose axis is a positive multiple, not of length 1, of the right
// unit axis (within the tolerance, once divided by its length): (1, 2, 2) for (1/3, 2/3, 2/3).
bool axis_is_a_multiple(const StudentAnswer& s, const std::vector<Number>& targets, const CheckPolicy& policy) {
    if (s.values.size() != 4 || targets.size() != 4) return false;
    double square = 0;
    for (std::size_t i = 0; i < 3; ++i) square += s.values[i].value.to_double() * s.values[i].value.to_double();
    const double len = std::sqrt(square);
    if (!(len > 0) || std::fabs(len - 1) < 1e-9) return false;
    StudentAnswer unit = s;
    for (std::size_t i = 0; i < 3; ++i) {
        unit.values[i] = {Number::approximate(s.values[i].value.to_double() / len), std::nullopt};
    }
    const std::vector<Comparison> c = compare_all(unit, AnswerShape::AxisAngle, targets, policy, false);
    return c[0].equal && c[1].equal && c[2].equal;
}

bool all_equal(const std::vector<Comparison>& c, std::size_t expected_size) {
    return c.size() == expected_size && std::all_of(c.begin(), c.end(), [](const Comparison& x) { return x.equal; });
}

// q and −q are the same rotation: the kind's default policy accepts −q.
bool negation_is_same_answer(Kind kind) { return kind_info(kind).negated == NegatedAnswer::SameRotation; }

CheckResult invalid(const InvalidAnswer& a) {
    CheckResult r;
    r.verdict = Verdict::Invalid;
    r.message = a.message;
    r.position = a.position;
    return r;
}

std::vector<ComponentResult> components_of(AnswerShape shape, const std::vector<Comparison>& c) {
    std::vector<ComponentResult> result;
    for (std::size_t i = 0; i < c.size(); ++i) result.push_back({component_name(shape, i), c[i].equal, c[i].equal});
    return result;
}

void add_note(CheckResult& r, std::string_view note) {
    if (std::find(r.notes.begin(), r.notes.end(), note) == r.notes.end()) r.notes.emplace_back(note);
}

} // namespace

CheckPolicy default_check_policy(Kind kind) {
    CheckPolicy policy;
    policy.accept_negated = negation_is_same_answer(kind);
    return policy;
}

std::span<const std::string_view> all_note_keys() { return notes; }

double decimal_tolerance(AnswerShape shape, std::span<const Number> values, const CheckPolicy& policy) {
    const Tolerance t = tolerance_of(shape, values, policy, Target::Answer);
    const double rule3 = t.angle ? t.degrees : t.place ? 0.5 * std::pow(10.0, *t.place) : 0.0;
    return std::max(rule3, policy.absolute_tolerance);
}

namespace {

// check_answer's work; `solved` is solve(problem).answer when the caller has it
// (the mistakes are then computed without solving the problem again).
CheckResult check_answer_with(const Problem& problem, const Answer& expected, std::string_view student_text,
                              const CheckPolicy& policy, const Answer* solved) {
    const AnswerShape shape = expected.shape;
    if (expected.values.size() != answer_value_count(shape)) {
        throw std::invalid_argument("check_answer: the expected answer has " + std::to_string(expected.values.size()) +
                                    " values, not the " + std::to_string(answer_value_count(shape)) + " of its shape");
    }
    // The mistakes are computed only when needed (most answers read in the expected
    // shape and are right), which is what makes grading fast.
    std::optional<std::vector<Mistake>> mistakes_made;
    auto mistakes = [&]() -> const std::vector<Mistake>& {
        if (!mistakes_made) {
            mistakes_made.emplace();
            try {
                *mistakes_made = solved ? common_mistakes(problem, *solved) : common_mistakes(problem);
            } catch (const Error&) {
                // a problem the solver cannot do has no mistakes to name; the answer is still checked
            }
        }
        return *mistakes_made;
    };

    // The expected shape first, as read_answer(text, shape, also) does; the shapes
    // of the mistakes only when the answer does not read in it.
    ReadAnswer read = read_answer(student_text, shape);
    if (std::holds_alternative<InvalidAnswer>(read)) {
        std::vector<AnswerShape> other_shapes;
        for (const auto& m : mistakes()) {
            if (m.shape != shape && std::find(other_shapes.begin(), other_shapes.end(), m.shape) == other_shapes.end()) {
                other_shapes.push_back(m.shape);
            }
        }
        if (!other_shapes.empty()) read = read_answer(student_text, shape, other_shapes);
    }
    if (const auto* bad = std::get_if<InvalidAnswer>(&read)) return invalid(*bad);
    const StudentAnswer& s = std::get<StudentAnswer>(read);
    const bool negation_allowed = policy.accept_negated && shape == AnswerShape::Quaternion;

    CheckResult result;
    result.read = s;
    if (s.radians) add_note(result, "given_in_radians");
    if (s.as_pure_quaternion) add_note(result, "vector_as_pure_quaternion");
    if (s.shape != shape) {
        // Read only because a mistake has this shape: name it, or refuse the shape.
        for (const auto& m : mistakes()) {
            if (m.shape == s.shape && all_equal(compare_all(s, m.shape, m.values, policy, false, Target::Mistake), m.values.size())) {
                result.verdict = Verdict::Incorrect;
                result.mistake = m.key;
                for (std::size_t i = 0; i < answer_value_count(shape); ++i) result.components.push_back({component_name(shape, i), false});
                return result;
            }
        }
        return invalid(std::get<InvalidAnswer>(read_answer(student_text, shape)));
    }

    const std::vector<Comparison> direct = compare_all(s, shape, expected.values, policy, false);
    if (all_equal(direct, expected.values.size())) {
        result.verdict = Verdict::Correct;
        result.score = 1.0;
        result.components = components_of(shape, direct);
        return result;
    }
    // θ = 180°: the turn about −v̂ is the same, and either axis is right.
    if (shape == AnswerShape::AxisAngle && expected.values[3] == Number(180)) {
        const std::vector<Comparison> flipped = compare_all(s, shape, expected.values, policy, true);
        if (all_equal(flipped, expected.values.size())) {
            result.verdict = Verdict::Correct;
            result.score = 1.0;
            result.components = components_of(shape, flipped);
            add_note(result, "negated_axis_half_turn");
            return result;
        }
    }
    const std::vector<Comparison> negated =
        shape == AnswerShape::Quaternion ? compare_all(s, shape, expected.values, policy, true) : std::vector<Comparison>{};
    if (all_equal(negated, expected.values.size())) {
        if (negation_allowed) {
            result.verdict = Verdict::Correct;
            result.score = 1.0;
            result.components = components_of(shape, negated);
            add_note(result, "negated_rotation");
            return result;
        }
        if (negation_is_same_answer(problem.kind)) add_note(result, "negated_rotation_refused");
    }

    for (const auto& m : mistakes()) {
        if (m.shape != shape) continue;
        if (all_equal(compare_all(s, shape, m.values, policy, false, Target::Mistake), m.values.size()) ||
            (negation_allowed && all_equal(compare_all(s, shape, m.values, policy, true, Target::Mistake), m.values.size()))) {
            result.mistake = m.key;
            break;
        }
    }
    // Credit for the work the answer shows: none for the components a named mistake's
    // rule gets right as well (the whole answer follows that rule), and none for zeros
    // matching zeros when no nonzero component is right.
    std::vector<bool> credit(direct.size());
    bool nonzero_right = false;
    for (std::size_t i = 0; i < direct.size(); ++i) {
        credit[i] = direct[i].equal;
        if (direct[i].equal && expected.values[i].sign() != 0) nonzero_right = true;
    }
    const bool any_equal = std::find(credit.begin(), credit.end(), true) != credit.end();
    if (any_equal && result.mistake) {
        std::fill(credit.begin(), credit.end(), false);
        add_note(result, "mistake_no_credit");
    } else if (any_equal && !nonzero_right) {
        std::fill(credit.begin(), credit.end(), false);
        add_note(result, "zeros_only");
    }
    // The chapter asks for v̂: an axis of the right direction but not of length 1 is
    // named, and only the angle earns credit.
    if (shape == AnswerShape::AxisAngle && !result.mistake && axis_is_a_multiple(s, expected.values, policy)) {
        add_note(result, "axis_not_unit");
    }
    bool any_right = false;
    for (std::size_t i = 0; i < direct.size(); ++i) {
        result.components.push_back({component_name(shape, i), direct[i].equal, credit[i]});
        if (credit[i]) {
            any_right = true;
            result.score += weight(shape, i);
        } else if (direct[i].too_few_figures) {
            add_note(result, "too_few_significant_figures");
        }
    }
    result.verdict = any_right ? Verdict::PartiallyCorrect : Verdict::Incorrect;
    return result;
}

} // namespace

CheckResult check_answer(const Problem& problem, const Answer& expected, std::string_view student_text,
                         const CheckPolicy& policy) {
    return check_answer_with(problem, expected, student_text, policy, nullptr);
}

CheckResult check_answer(const Solution& solution, std::string_view student_text, const CheckPolicy& policy) {
    return check_answer_with(solution.problem, solution.answer, student_text, policy, &solution.answer);
}

} // namespace qtutor
