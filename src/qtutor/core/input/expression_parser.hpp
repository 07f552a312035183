#pragma once

// The grammar of numbers as users type them, over the tokens of input_lexer:
// what the readers of input_parser.cpp (numbers, quaternions, vectors, angles)
// and written_answer.cpp (answers of any shape) share. Not a public interface.

#include <algorithm>
#include <array>
#include <cstddef>
#include <deque>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/input/input_lexer.hpp"
#include "qtutor/core/input/input_parser.hpp"
#include "qtutor/core/math/angle.hpp"
#include "qtutor/core/math/exact.hpp"
#include "qtutor/core/math/number.hpp"

namespace qtutor::detail {

// Grammar (a recursive-descent parser over the tokens of input_lexer):
//   sum      := term (('+' | '-') term)*
//   term     := chain [unit (('*' | '/') juxt)*]    units only in a + bi + cj + dk
//   chain    := juxt (('*' | '/') juxt)*
//   juxt     := factor implicit*                    implicit: a factor that starts with
//                                                   √ sqrt π pi ( { \frac, never a digit
//   factor   := ('+' | '-') factor | primary ['^' factor]
//   primary  := NUMBER | '(' sum ')' | '{' sum '}' | root factor | π | \frac{sum}{sum} | unit
//             | function                           answer mode only, as are powers
//   function := (cos | sin | tan) argument | (acos | arccos | cos^-1 | asin | ... ) argument
//             | (e '^' factor | exp '(' sum ')')   argument := '(' sum [unit] ')' | NUMBER [unit]
// A unit after a whole chain scales the chain (√2/2 i is (√2/2)·i), while side-by-side
// factors bind tighter than * and / (1/2√3 is 1/(2√3)), as textbooks write them.
// cos, sin and tan take degrees unless the argument has π or is marked rad; acos, asin and
// atan give radians (a multiple of π), which an angle answer reads as the angle itself.
// Exact where the exact arithmetic has the value (cos 15°, 2^(-1/2), √(2 + √3)), a decimal
// approximation otherwise. In a bracket without commas, white space separates components
// as in MATLAB (m_space_separates): [1 -2 3] is three numbers, [1 - 2 3] two.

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
    std::array<Number, 4> parts{};
    bool has_unit = false;
    int pi_power = 0;
    std::size_t pi_position = 0; // where π first appeared, for errors about it
    // What answer checking needs to know of how each part was written: how many
    // terms wrote it, and its digits when that was one number literal (0.707, 0.707i).
    std::array<int, 4> terms{};
    std::array<std::optional<LiteralDigits>, 4> literals{};
    bool bare_unit = false; // just i, j or k, so a factor next to it is that part's coefficient
    bool arc = false;       // holds the result of acos, asin or atan (an angle in radians)

    bool is_zero() const {
        return std::all_of(parts.begin(), parts.end(), [](const Number& p) { return p.is_zero(); });
    }
};

// Whether the token is the word (or one of the words), in any case: "Deg", "RAD".
bool is_word(const Token& t, std::string_view word);
bool is_any_word(const Token& t, std::initializer_list<std::string_view> words);

// An angle's unit mark after a number: ° deg degree degrees, rad radian radians.
enum class AngleMark { None, Degrees, Radians };

// The token cursor, its errors and the grammar; the readers derive from it.
class ExpressionParser {
protected:
    explicit ExpressionParser(std::string_view text);

    // ---- tokens ----

    const Token& peek(std::size_t ahead = 0) const { return m_tokens[std::min(m_index + ahead, m_tokens.size() - 1)]; }
    bool at(TokenKind kind) const { return peek().kind == kind; }
    const Token& advance();
    bool accept(TokenKind kind);
    [[noreturn]] void fail(const std::string& message, std::size_t position) const;

    // Runs exact arithmetic, turning its errors into InputErrors at `position`.
    template <typename F>
    void guarded(std::size_t position, F&& compute) const {
        try {
            compute();
        } catch (const OverflowError& e) {
            fail(e.what(), position);
        } catch (const MathError& e) {
            fail(e.what(), position);
        }
    }

    void expect_input(const std::string& what) const;
    void expect_end(const std::string& what) const;
    bool starts_vector() const;

    // A number or sum in the current mode: sum := term (('+' | '-') term)*.
    Value sum();

    // Reads an angle's unit mark if one is next; `position` is set to where it starts.
    AngleMark angle_mark(std::size_t& position);
    // The angle a value with its mark writes: degrees unless it has π (radians) or is marked
    // rad. Fails (π², π marked as degrees) at the value's π or at the mark.
    Angle angle_of(const Value& v, AngleMark mark, std::size_t mark_position) const;

    // Called right after the opening bracket of a list: how its components are separated.
    // A ';' with ',' is a MATLAB matrix when it has 3 rows of 3 entries, and otherwise
    // each ',' between digits is a decimal comma (0,707), merged here into one number.
    struct ListSeparators {
        bool commas = false;     // ',' separates (no white space does)
        bool semicolons = false; // ';' separates rows, or components written with decimal commas
    };
    ListSeparators list_separators();
    // Whether white space before the next token ends a component (m_space_separates).
    bool space_before_next() const { return m_space_separates && peek().begin > m_last_end; }

    bool m_space_separates = false; // in a bracket without commas: white space separates
    Mode m_mode = Mode::Number;
    int m_depth = 0;           // factors being read, one inside the other
    std::size_t m_last_end = 0; // where the last token read ends
    unsigned m_seen_units = 0; // bit n set once unit n (1 = i, 2 = j, 3 = k) was read

private:
    [[noreturn]] void expected_number() const;
    bool units_allowed() const { return m_mode == Mode::Quaternion || m_mode == Mode::Answer; }
    bool starts_unit() const;
    bool starts_root() const { return at(TokenKind::Root) || is_word(peek(), "sqrt"); }
    bool starts_pi() const { return at(TokenKind::Pi) || is_word(peek(), "pi"); }
    bool starts_fraction() const;
    bool starts_implicit_factor() const;
    bool starts_function() const;
    bool sign_starts_component() const;

    // ---- arithmetic on partial results ----

    Value add(Value a, const Value& b, std::size_t position) const;
    Value multiply(const Value& a, const Value& b, std::size_t position) const;
    Value divide(Value a, const Value& b, std::size_t position) const;

    // ---- grammar ----

    Value term();
    Value chain();
    Value apply_operator(const Value& left);
    Value juxtaposition();
    Value factor();
    Value primary();
    Value literal();
    Value group(TokenKind closer, const char* missing);
    Value root();
    Value pi();
    Value fraction();
    Value unit();
    Value power(const Value& base);
    Value function();
    Value trig(const std::string& name, std::size_t position);
    Value arc(const std::string& name, std::size_t position);
    Value exponential(std::size_t position);
    Value argument(const std::string& name, bool angle, AngleMark& mark, std::size_t& mark_position);
    Number root_of(const Number& x, std::size_t position) const;

    std::string_view m_text;
    std::vector<Token> m_tokens;
    std::size_t m_index = 0;
    std::deque<std::string> m_merged; // the texts of decimal-comma numbers, read as 0.707
};

} // namespace qtutor::detail
