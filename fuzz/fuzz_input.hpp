#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

// Helpers shared by the libFuzzer harnesses.
namespace qtutor::fuzz {

// The fuzzer's bytes as text.
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// The text cut at '\n' (a final empty line dropped): one operand a line, so
// that operands may hold spaces as a quoted shell argument can.
inline std::vector<std::string> lines(std::string_view text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        out.emplace_back(text.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

// Stops the fuzzer on a broken promise (a crash it reports with the input).
[[noreturn]] inline void broken_promise() { __builtin_trap(); }

} // namespace qtutor::fuzz
