// libFuzzer harness of the roster CSV that `qtutor sheet --roster` reads
// (read_roster from a stream, as it reads the file). A qtutor::Error is the
// expected refusal of a bad roster; anything else thrown, a crash, a hang or a
// sanitizer report is a bug. A roster that is read keeps its promises: ids
// are there and unique.
#include <cstddef>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>

#include "fuzz_input.hpp"
#include "qtutor/cli/roster.hpp"
#include "qtutor/core/base/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace qtutor;
    std::istringstream in{std::string(fuzz::as_text(data, size))};
    try {
        const auto roster = cli::read_roster(in, "roster.csv");
        if (roster.empty()) fuzz::broken_promise();
        std::set<std::string> ids;
        for (const auto& student : roster) {
            if (student.id.empty() || !ids.insert(student.id).second) fuzz::broken_promise();
        }
    } catch (const Error& e) {
        if (std::string(e.what()).empty()) fuzz::broken_promise();
    }
    return 0;
}
