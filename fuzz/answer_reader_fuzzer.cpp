// libFuzzer harness of what students type: the answer reader for every shape,
// and the checker on fixed problems (exact, approximate, with a mistake of
// another shape). Any exception, crash, hang or sanitizer report is a bug: the
// reader and the checker promise never to throw for student text.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/input/answer_reader.hpp"
#include "qtutor/core/input/problem_reader.hpp"
#include "qtutor/core/solve/solve.hpp"

namespace {

using namespace qtutor;

struct FixedItem {
    Problem problem;
    Answer answer;
    CheckPolicy policy;
};

FixedItem fixed(Kind kind, const std::vector<std::string>& operands) {
    FixedItem item;
    item.problem = read_problem(kind, operands);
    item.answer = solve(item.problem).answer;
    item.policy = default_check_policy(kind);
    return item;
}

// Example 5.c.1, a dot product (a quaternion is read to name dot.as_product),
// Example 7.1 (an approximate angle) and a rotation (−q accepted, roots).
const std::vector<FixedItem>& items() {
    static const std::vector<FixedItem> all{
        fixed(Kind::Product, {"[2,1,0,1]", "[3,1,2,1]"}),
        fixed(Kind::Dot, {"[2,0,-3,1]", "[3,1,-2,1]"}),
        fixed(Kind::Angle, {"[2/sqrt(6), 1/sqrt(6), 0, -1/sqrt(6)]", "[1/2, 1/2, -1/2, 1/2]"}),
        fixed(Kind::Rotation, {"(1,0,1)", "90"}),
        fixed(Kind::Parts, {"[5,3,1,7]"}),
        fixed(Kind::Matrix, {"[sqrt(3)/2, 0, 0, 1/2]"}),
    };
    return all;
}


// The reader's promises about what it returns; a broken one stops the fuzzer.
void check_reading(const ReadAnswer& read, std::string_view text) {
    if (const auto* bad = std::get_if<InvalidAnswer>(&read)) {
        if (bad->message.empty() || bad->position > text.size()) __builtin_trap();
        return;
    }
    const auto& a = std::get<StudentAnswer>(read);
    if (a.values.size() != answer_value_count(a.shape)) __builtin_trap();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    for (const AnswerShape shape : {AnswerShape::Scalar, AnswerShape::Angle, AnswerShape::Quaternion,
                                    AnswerShape::Vector, AnswerShape::Matrix, AnswerShape::Parts}) {
        check_reading(read_answer(text, shape), text);
    }
    for (const auto& item : items()) {
        const CheckResult r = check_answer(item.problem, item.answer, text, item.policy);
        if (r.score < 0 || r.score > 1 + 1e-12) __builtin_trap();
        if (r.verdict == Verdict::Invalid && (r.read.has_value() || r.position > text.size())) __builtin_trap();
        if (r.verdict == Verdict::Correct && r.score < 1 - 1e-12) __builtin_trap();
    }
    return 0;
}
