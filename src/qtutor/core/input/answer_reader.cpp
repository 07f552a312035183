#include "qtutor/core/input/answer_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <optional>

#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/input/input_parser.hpp"

namespace qtutor {

namespace {

// A piece of the answer's text and where it starts in the whole text, so that
// positions of errors inside it point into what the student typed.
struct Piece {
    std::size_t offset = 0;
    std::string_view text;
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

Piece trim(Piece p) {
    while (!p.text.empty() && is_space(p.text.front())) {
        p.text.remove_prefix(1);
        ++p.offset;
    }
    while (!p.text.empty() && is_space(p.text.back())) p.text.remove_suffix(1);
    return p;
}

Piece sub(const Piece& p, std::size_t from, std::size_t to = std::string_view::npos) {
    const std::size_t end = std::min(to, p.text.size());
    return trim(Piece{p.offset + from, p.text.substr(from, end - from)});
}

bool starts_with(std::string_view text, std::size_t at, std::string_view s) { return text.substr(at).starts_with(s); }

// +1 for an opening bracket at `at`, −1 for a closing one, 0 otherwise; `length`
// is set to the bytes of the bracket. LaTeX environments count as brackets.
int bracket_at(std::string_view text, std::size_t at, std::size_t& length) {
    length = 1;
    switch (text[at]) {
    case '(': case '[': case '{': case '<': return 1;
    case ')': case ']': case '}': case '>': return -1;
    default: break;
    }
    static constexpr std::string_view openers[] = {"\u27E8", "\\langle", "\\begin"};
    static constexpr std::string_view closers[] = {"\u27E9", "\\rangle", "\\end"};
    for (const auto o : openers) {
        if (starts_with(text, at, o)) {
            length = o.size();
            return 1;
        }
    }
    for (const auto c : closers) {
        if (starts_with(text, at, c)) {
            length = c.size();
            return -1;
        }
    }
    return 0;
}

bool is_letter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }

// A separator of the real part and the vector part at `at`: ',' ';' or the word "and".
std::size_t separator_at(std::string_view text, std::size_t at) {
    if (text[at] == ',' || text[at] == ';') return 1;
    if (starts_with(text, at, "and") && (at == 0 || !is_letter(text[at - 1])) &&
        (at + 3 >= text.size() || !is_letter(text[at + 3]))) {
        return 3;
    }
    return 0;
}

constexpr std::string_view approx_sign = "\u2248";

// Where each top-level (outside all brackets) occurrence of what `match` finds
// starts, with its length.
template <typename Match>
std::vector<std::pair<std::size_t, std::size_t>> top_level(std::string_view text, Match match) {
    std::vector<std::pair<std::size_t, std::size_t>> found;
    int depth = 0;
    for (std::size_t i = 0; i < text.size();) {
        std::size_t length = 1;
        const int delta = bracket_at(text, i, length);
        if (delta != 0) {
            depth += delta;
        } else if (depth == 0) {
            if (const std::size_t n = match(text, i); n > 0) {
                found.emplace_back(i, n);
                length = n;
            }
        }
        i += length;
    }
    return found;
}

// The piece after its label: everything up to the last top-level '=', '≈' or ':'
// (q = [1, 2, 3, 4], θ ≈ 65.9°, L(q) = √9 = 3, real part: 5) is a name, or working, and not read.
Piece strip_label(const Piece& p) {
    const auto equals = top_level(p.text, [](std::string_view t, std::size_t at) -> std::size_t {
        if (t[at] == '=' || t[at] == ':') return 1;
        if (starts_with(t, at, approx_sign)) return approx_sign.size();
        return 0;
    });
    if (equals.empty()) return p;
    const auto [at, length] = equals.back();
    return sub(p, at + length);
}

// "after '='" (or '≈', ':'): the sign a label ended with, right before an empty answer at `end`.
std::string after_sign(std::string_view text, std::size_t end) {
    std::size_t at = std::min(end, text.size());
    while (at > 0 && is_space(text[at - 1])) --at;
    if (at >= approx_sign.size() && text.substr(at - approx_sign.size(), approx_sign.size()) == approx_sign) {
        return " after '" + std::string(approx_sign) + "'";
    }
    if (at > 0) return " after '" + std::string(1, text[at - 1]) + "'";
    return {};
}

std::string plural(std::size_t n, const std::string& word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// A failure to fit the expected shape, or to read at all.
struct Refusal {
    std::string message;
    std::size_t position;
};

// What a well-formed item looks like, whatever was expected.
enum class Reading { Number, UnitSum, Quaternion, Vector, RealAndVector, Matrix, OtherList };

Reading reading_of(const WrittenItem& item) {
    if (!item.is_list) return item.has_unit ? Reading::UnitSum : Reading::Number;
    const auto& items = item.items;
    const bool all_numbers = std::none_of(items.begin(), items.end(), [](const WrittenItem& i) { return i.is_list; });
    const auto is_triple = [](const WrittenItem& i) { return i.is_list && i.items.size() == 3; };
    if (all_numbers && items.size() == 4) return Reading::Quaternion;
    if (all_numbers && items.size() == 3) return Reading::Vector;
    if (items.size() == 2 && !items[0].is_list && is_triple(items[1])) return Reading::RealAndVector;
    if (items.size() == 3 && std::all_of(items.begin(), items.end(), is_triple)) return Reading::Matrix;
    return Reading::OtherList;
}

// What a well-formed item reads as, for "this reads as ...".
std::string reads_as(const WrittenItem& item) {
    switch (reading_of(item)) {
    case Reading::Number: return "a number";
    case Reading::UnitSum:
    case Reading::Quaternion: return "a quaternion";
    case Reading::Vector: return "a vector";
    case Reading::RealAndVector: return "a quaternion written as [a, (x, y, z)]";
    case Reading::Matrix: return "a matrix";
    case Reading::OtherList: break;
    }
    return "a list of " + plural(item.items.size(), "component");
}

class Reader {
public:
    Reader(std::string_view text, AnswerShape expected) : m_text(text), m_expected(expected) {}

    ReadAnswer run() {
        try {
            if (m_expected == AnswerShape::Parts) return read_parts();
            if (m_expected == AnswerShape::AxisAngle) return read_axis_angle();
            return read_single();
        } catch (const Refusal& r) {
            return InvalidAnswer{r.message, r.position};
        }
    }

private:
    [[noreturn]] static void refuse(std::string message, std::size_t position) {
        throw Refusal{std::move(message), position};
    }

    std::string expected_text() const { return "expected " + shape_description(m_expected); }

    [[noreturn]] void wrong_shape(const WrittenItem& item, std::size_t offset) const {
        refuse(expected_text() + "; this reads as " + reads_as(item), offset + item.begin);
    }

    // Reads a piece as a written answer; a text that does not parse is refused where it stops.
    static WrittenAnswer parse(const Piece& p) {
        try {
            WrittenAnswer written = parse_written_answer(p.text);
            // \left[ \begin{matrix} ... \end{matrix} \right]: the brackets around a LaTeX matrix add nothing.
            while (written.item.is_list && written.item.items.size() == 1 &&
                   written.item.items.front().bracket == WrittenBracket::Environment) {
                WrittenItem inner = std::move(written.item.items.front());
                written.item = std::move(inner);
            }
            return written;
        } catch (const InputError& e) {
            refuse(e.what(), p.offset + e.position());
        } catch (const Error& e) {
            refuse(e.what(), p.offset);
        }
    }

    void require_text(const Piece& p, const std::string& what) const {
        if (p.text.empty()) refuse("empty answer: expected " + what, p.offset);
    }

    // ---- one answer of a shape other than parts ----

    ReadAnswer read_single() {
        const Piece whole = trim(Piece{0, m_text});
        require_text(whole, shape_description(m_expected));
        const Piece p = strip_label(whole);
        if (p.text.empty()) refuse(expected_text() + after_sign(m_text, p.offset), p.offset);
        const auto commas = top_level(p.text, [](std::string_view t, std::size_t at) -> std::size_t {
            return t[at] == ',' || t[at] == ';' ? 1 : 0;
        });
        if (!commas.empty()) {
            const bool one_value = m_expected == AnswerShape::Scalar || m_expected == AnswerShape::Angle;
            refuse(expected_text() + (one_value ? "; found more than one value" : ": put the components in brackets"),
                   p.offset + commas.front().first);
        }
        const WrittenAnswer written = parse(p);
        StudentAnswer answer;
        answer.shape = m_expected;
        if (m_expected != AnswerShape::Angle && written.unit != WrittenAngleUnit::None) {
            refuse(expected_text() + "; an angle unit does not belong here", p.offset + written.unit_position);
        }
        switch (m_expected) {
        case AnswerShape::Scalar: answer.values.push_back(number_of(written.item, p.offset, false)); break;
        case AnswerShape::Angle: angle(answer, written, p.offset); break;
        case AnswerShape::Quaternion: quaternion(answer, written.item, p.offset); break;
        case AnswerShape::Vector: vector(answer, written.item, p.offset); break;
        case AnswerShape::Matrix: matrix(answer, written.item, p.offset); break;
        case AnswerShape::Parts:     // read_parts
        case AnswerShape::AxisAngle: // read_axis_angle
            break;
        }
        return answer;
    }

    // Part `index` of a number or sum: exact, or approximate when π is in it.
    static AnswerValue part(const WrittenItem& item, std::size_t index) {
        const Number& c = item.parts[index];
        if (item.pi_power == 0) return {c, item.literals[index]};
        if (c.is_zero()) return {Number(0), std::nullopt};
        return {Number::approximate(c.to_double() * std::pow(std::numbers::pi, item.pi_power)), std::nullopt};
    }

    // A component inside brackets, or a whole scalar answer: a number without units.
    AnswerValue number_of(const WrittenItem& item, std::size_t offset, bool component) const {
        if (item.is_list) {
            if (!component) wrong_shape(item, offset);
            refuse("expected a number, found a bracketed list", offset + item.begin);
        }
        if (item.has_unit) {
            if (!component) wrong_shape(item, offset);
            refuse("i, j and k cannot be used inside brackets: write [a, b, c, d] or a + bi + cj + dk",
                   offset + item.begin);
        }
        return part(item, 0);
    }

    void components(StudentAnswer& answer, const std::vector<WrittenItem>& items, std::size_t offset) const {
        for (const auto& item : items) answer.values.push_back(number_of(item, offset, true));
    }

    void angle(StudentAnswer& answer, const WrittenAnswer& written, std::size_t offset) const {
        const WrittenItem& item = written.item;
        if (item.is_list || item.has_unit) wrong_shape(item, offset);
        const Number& x = item.parts[0];
        if (item.pi_power == 0) {
            if (written.unit == WrittenAngleUnit::Radians) {
                answer.radians = true;
                answer.values.push_back({Angle::from_radians(x.to_double()).degrees, item.literals[0]});
                return;
            }
            answer.values.push_back({x, item.literals[0]});
            return;
        }
        if (item.pi_power != 1) {
            refuse("an angle must be a number of degrees or a multiple of \u03C0", offset + item.pi_position);
        }
        if (written.unit == WrittenAngleUnit::Degrees) {
            refuse("an angle written with \u03C0 is in radians, not degrees", offset + written.unit_position);
        }
        // acos(0.5) is the angle itself, whichever unit a calculator would show it in.
        answer.radians = !(item.arc && written.unit == WrittenAngleUnit::None);
        if (!x.is_exact() || !x.exact().is_rational()) {
            answer.values.push_back({Number::approximate(x.to_double() * 180.0), std::nullopt});
            return;
        }
        try {
            answer.values.push_back({Angle::from_pi_radians(x.exact().rational()).degrees, std::nullopt});
        } catch (const Error&) {
            refuse("number too large for exact arithmetic", offset + item.begin);
        }
    }

    [[noreturn]] void count_error(const WrittenItem& list, std::size_t offset, const std::string& what,
                                  std::size_t wanted, const std::string& hint = {}) const {
        const std::size_t n = list.items.size();
        const std::size_t at = n > wanted ? list.items[wanted].begin : (list.end > 0 ? list.end - 1 : list.begin);
        refuse(what + " has " + std::to_string(wanted) + " components, found " + std::to_string(n) + hint, offset + at);
    }

    void quaternion(StudentAnswer& answer, const WrittenItem& item, std::size_t offset) const {
        if (!item.is_list) {
            if (!item.has_unit) wrong_shape(item, offset);
            for (std::size_t i = 0; i < 4; ++i) answer.values.push_back(part(item, i));
            return;
        }
        const auto& items = item.items;
        if (items.size() == 2 && items[1].is_list) {
            // [a, (x, y, z)]
            answer.values.push_back(number_of(items[0], offset, true));
            if (items[1].items.size() != 3) count_error(items[1], offset, "a vector part", 3);
            components(answer, items[1].items, offset);
            return;
        }
        if (items.size() == 4) {
            components(answer, items, offset);
            return;
        }
        const Reading reading = reading_of(item);
        if (reading == Reading::Vector || reading == Reading::Matrix) wrong_shape(item, offset);
        count_error(item, offset, "a quaternion", 4, items.size() == 2 ? " (or write [a, (x, y, z)])" : "");
    }

    void vector(StudentAnswer& answer, const WrittenItem& item, std::size_t offset) const {
        if (!item.is_list) {
            // x i + y j + z k: a vector only without a real part.
            if (!item.has_unit || !item.parts[0].is_zero()) wrong_shape(item, offset);
            for (std::size_t i = 1; i < 4; ++i) answer.values.push_back(part(item, i));
            return;
        }
        const Reading reading = reading_of(item);
        if (reading == Reading::Vector) {
            components(answer, item.items, offset);
            return;
        }
        // [0, x, y, z]: the pure quaternion [0, v′] of q[0, v]q̃, whose vector part is the answer.
        if (reading == Reading::Quaternion && number_of(item.items[0], offset, true).value.is_zero() &&
            item.items[0].parts[0].is_exact()) {
            answer.as_pure_quaternion = true;
            components(answer, std::vector<WrittenItem>(item.items.begin() + 1, item.items.end()), offset);
            return;
        }
        if (reading != Reading::OtherList) wrong_shape(item, offset);
        count_error(item, offset, "a vector", 3);
    }

    void matrix(StudentAnswer& answer, const WrittenItem& item, std::size_t offset) const {
        if (!item.is_list) wrong_shape(item, offset);
        const auto& rows = item.items;
        const bool any_row = std::any_of(rows.begin(), rows.end(), [](const WrittenItem& r) { return r.is_list; });
        if (!any_row) {
            if (rows.size() == 9) {
                refuse(expected_text() + ": write it row by row, [[a, b, c], [d, e, f], [g, h, i]]",
                       offset + item.begin);
            }
            wrong_shape(item, offset);
        }
        if (rows.size() != 3) {
            const std::size_t at = rows.size() > 3 ? rows[3].begin : (item.end > 0 ? item.end - 1 : item.begin);
            refuse("a matrix has 3 rows, found " + std::to_string(rows.size()), offset + at);
        }
        for (std::size_t r = 0; r < 3; ++r) {
            if (!rows[r].is_list) {
                refuse("each row of the matrix is a list of 3 entries, such as [1, 0, 0]", offset + rows[r].begin);
            }
            const std::size_t n = rows[r].items.size();
            if (n != 3) {
                const std::size_t at = n > 3 ? rows[r].items[3].begin : (rows[r].end > 0 ? rows[r].end - 1 : rows[r].begin);
                refuse("row " + std::to_string(r + 1) + " of the matrix has 3 entries, found " + std::to_string(n),
                       offset + at);
            }
        }
        for (const auto& row : rows) components(answer, row.items, offset);
    }

    // ---- parts: a real part and a vector part ----

    ReadAnswer read_parts() {
        const Piece whole = trim(Piece{0, m_text});
        require_text(whole, shape_description(AnswerShape::Parts));
        const auto separators = top_level(whole.text, separator_at);
        StudentAnswer answer;
        answer.shape = AnswerShape::Parts;
        if (separators.empty()) {
            // [5, (3, 1, 7)], perhaps after a label.
            const Piece p = strip_label(whole);
            if (p.text.empty()) refuse(expected_text() + after_sign(m_text, p.offset), p.offset);
            const WrittenAnswer written = parse(p);
            const WrittenItem& item = written.item;
            if (written.unit != WrittenAngleUnit::None) {
                refuse(expected_text() + "; an angle unit does not belong here", p.offset + written.unit_position);
            }
            if (reading_of(item) != Reading::RealAndVector || reading_of(item.items[1]) != Reading::Vector) {
                wrong_shape(item, p.offset);
            }
            answer.values.push_back(number_of(item.items[0], p.offset, true));
            components(answer, item.items[1].items, p.offset);
            return answer;
        }
        if (separators.size() > 1) {
            refuse(expected_text() + ": put the vector part in parentheses", whole.offset + separators[1].first);
        }
        const auto [at, length] = separators.front();
        const Piece real = strip_label(sub(whole, 0, at));
        const Piece vec = strip_label(sub(whole, at + length));
        if (real.text.empty()) refuse("expected the real part, a number such as 5, before the separator", real.offset);
        if (vec.text.empty()) refuse("expected the vector part, a vector such as (3, 1, 7)", vec.offset);

        const WrittenAnswer real_written = parse(real);
        if (real_written.item.is_list || real_written.item.has_unit || real_written.unit != WrittenAngleUnit::None) {
            refuse("expected the real part, a number such as 5; this reads as " + reads_as(real_written.item),
                   real.offset + real_written.item.begin);
        }
        answer.values.push_back(part(real_written.item, 0));

        const WrittenAnswer vec_written = parse(vec);
        const WrittenItem& v = vec_written.item;
        if (vec_written.unit != WrittenAngleUnit::None) {
            refuse("expected the vector part; an angle unit does not belong here", vec.offset + vec_written.unit_position);
        }
        if (!v.is_list && v.has_unit && v.parts[0].is_zero()) {
            for (std::size_t i = 1; i < 4; ++i) answer.values.push_back(part(v, i));
            return answer;
        }
        const Reading reading = reading_of(v);
        if (reading == Reading::OtherList &&
            std::none_of(v.items.begin(), v.items.end(), [](const WrittenItem& i) { return i.is_list; })) {
            count_error(v, vec.offset, "a vector part", 3);
        }
        if (reading != Reading::Vector) {
            refuse("expected the vector part, a vector such as (3, 1, 7); this reads as " + reads_as(v), vec.offset + v.begin);
        }
        components(answer, v.items, vec.offset);
        return answer;
    }

    // ---- axis-angle: a unit axis and an angle ----

    // The piece without a leading word such as "axis" or "angle" (any case), and then
    // without a label (v̂ = ..., θ: ...).
    static Piece without_word(const Piece& p, std::string_view word) {
        Piece rest = p;
        if (rest.text.size() >= word.size()) {
            bool same = true;
            for (std::size_t i = 0; i < word.size(); ++i) {
                same = same && std::tolower(static_cast<unsigned char>(rest.text[i])) == word[i];
            }
            if (same && (rest.text.size() == word.size() || !is_letter(rest.text[word.size()]))) rest = sub(rest, word.size());
        }
        return strip_label(rest);
    }

    // (x, y, z), or (x, y, z)/d: the axis as a vector over a common divisor.
    void axis(StudentAnswer& answer, const Piece& p) const {
        const auto slashes = top_level(p.text, [](std::string_view t, std::size_t at) -> std::size_t { return t[at] == '/' ? 1 : 0; });
        std::size_t bracket_length = 0;
        const bool over = slashes.size() == 1 && !p.text.empty() && bracket_at(p.text, 0, bracket_length) > 0;
        const Piece vec = over ? sub(p, 0, slashes.front().first) : p;
        const WrittenAnswer written = parse(vec);
        if (written.unit != WrittenAngleUnit::None) {
            refuse("expected the axis, a vector such as (1, 2, 2)/3; an angle unit does not belong here",
                   vec.offset + written.unit_position);
        }
        StudentAnswer read;
        vector(read, written.item, vec.offset);
        if (!over) {
            answer.values = std::move(read.values);
            return;
        }
        const Piece divisor = sub(p, slashes.front().first + 1);
        if (divisor.text.empty()) refuse("expected a number after '/'", divisor.offset);
        const WrittenAnswer d = parse(divisor);
        const AnswerValue by = number_of(d.item, divisor.offset, false);
        if (by.value.is_zero()) refuse("the axis is divided by zero", divisor.offset);
        for (const AnswerValue& v : read.values) answer.values.push_back({v.value / by.value, std::nullopt});
    }

    ReadAnswer read_axis_angle() {
        const Piece whole = trim(Piece{0, m_text});
        require_text(whole, shape_description(AnswerShape::AxisAngle));
        const auto separators = top_level(whole.text, separator_at);
        if (separators.empty()) refuse(expected_text() + ": separate the axis and the angle with a comma", whole.offset + whole.text.size());
        if (separators.size() > 1) {
            refuse(expected_text() + ": put the axis components in brackets", whole.offset + separators[1].first);
        }
        const auto [at, length] = separators.front();
        const Piece axis_piece = without_word(sub(whole, 0, at), "axis");
        const Piece angle_piece = without_word(sub(whole, at + length), "angle");
        if (axis_piece.text.empty()) refuse("expected the axis, a vector such as (1, 2, 2)/3, before the comma", axis_piece.offset);
        if (angle_piece.text.empty()) refuse("expected the angle, such as 90°, after the comma", angle_piece.offset);
        StudentAnswer answer;
        answer.shape = AnswerShape::AxisAngle;
        axis(answer, axis_piece);
        const WrittenAnswer angle_written = parse(angle_piece);
        if (angle_written.item.is_list || angle_written.item.has_unit) {
            refuse("expected the angle, such as 90°; this reads as " + reads_as(angle_written.item),
                   angle_piece.offset + angle_written.item.begin);
        }
        angle(answer, angle_written, angle_piece.offset);
        return answer;
    }

    std::string_view m_text;
    AnswerShape m_expected;
};

} // namespace

std::vector<Number> StudentAnswer::numbers() const {
    std::vector<Number> out;
    out.reserve(values.size());
    for (const AnswerValue& v : values) out.push_back(v.value);
    return out;
}

std::string shape_description(AnswerShape shape) {
    switch (shape) {
    case AnswerShape::Scalar: return "a number such as 14";
    case AnswerShape::Angle: return "an angle such as 65.9\u00B0";
    case AnswerShape::Quaternion: return "a quaternion such as [1, 2, 3, 4]";
    case AnswerShape::Vector: return "a vector such as (1, 2, 3)";
    case AnswerShape::Matrix: return "a matrix such as [[1, 0, 0], [0, 1, 0], [0, 0, 1]]";
    case AnswerShape::Parts: return "the real part and the vector part, such as 5, (3, 1, 7)";
    case AnswerShape::AxisAngle: return "the axis and the angle, such as (1, 2, 2)/3, 90\u00B0";
    }
    return "an answer";
}

ReadAnswer read_answer(std::string_view text, AnswerShape expected) {
    if (text.size() > max_answer_length) {
        return InvalidAnswer{"the answer is longer than " + std::to_string(max_answer_length) + " bytes", max_answer_length};
    }
    return Reader(text, expected).run();
}

ReadAnswer read_answer(std::string_view text, AnswerShape expected, std::span<const AnswerShape> also) {
    ReadAnswer result = read_answer(text, expected);
    if (std::holds_alternative<StudentAnswer>(result)) return result;
    for (const AnswerShape shape : also) {
        if (shape == expected) continue;
        ReadAnswer other = read_answer(text, shape);
        if (std::holds_alternative<StudentAnswer>(other)) return other;
    }
    return result;
}

} // namespace qtutor
