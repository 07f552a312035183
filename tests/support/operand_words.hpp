#pragma once

#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace qtutor::testing {

// The operands of a usage example as `qtutor solve` gets them from the shell:
// "(1,0,0) 90 (0,1,2)" → {"(1,0,0)", "90", "(0,1,2)"}.
inline std::vector<std::string> operand_words(std::string_view text) {
    std::istringstream in{std::string(text)};
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

} // namespace qtutor::testing
