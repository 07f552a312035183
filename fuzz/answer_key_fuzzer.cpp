// libFuzzer harness of the JSON answer key that `qtutor check` and `qtutor
// grade` read (read_answer_key from a stream): every variant in scope, so
// every item is solved again and compared with its stored answer, then each
// item made checkable and an answer checked against it. A qtutor::Error is
// the expected refusal of a bad key; anything else thrown (nlohmann's own
// exceptions included), a crash, a hang or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_input.hpp"
#include "qtutor/core/check/answer_checker.hpp"
#include "qtutor/core/base/errors.hpp"
#include "qtutor/render/key/answer_key_reader.hpp"

namespace {

using namespace qtutor;

void read_key(const std::string& text, const AnswerKeyScope& scope) {
    std::istringstream in(text);
    try {
        const AnswerKey key = read_answer_key(in, "key.json", scope);
        if (key.variants().empty()) fuzz::broken_promise();
        for (const auto& variant : key.variants()) {
            for (const auto& item : variant.items) {
                const CheckableItem checkable = key.checkable(item);
                const CheckResult r =
                    check_answer(checkable.problem(), checkable.expected(), "[4, 3, 4, 7]", checkable.policy());
                if (r.score < 0 || r.score > 1 + 1e-12) fuzz::broken_promise();
            }
        }
    } catch (const Error& e) {
        if (std::string(e.what()).empty()) fuzz::broken_promise();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(qtutor::fuzz::as_text(data, size));
    read_key(text, {});
    // What `qtutor check` reads without --student: the first variant only.
    AnswerKeyScope first;
    first.first_variant_only = true;
    read_key(text, first);
    return 0;
}
