#include "qtutor/cli/error_report.hpp"

#include <string>

namespace qtutor::cli {

namespace {

// Columns a terminal gives the first `bytes` bytes of UTF-8 text: one per
// code point, so the caret lands under the right character after √ or −.
std::size_t display_columns(std::string_view text, std::size_t bytes) {
    std::size_t columns = 0;
    for (std::size_t i = 0; i < bytes && i < text.size(); ++i) {
        if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++columns;
    }
    return columns;
}

} // namespace

void report_error(std::ostream& out, std::string_view message) { out << "qtutor: error: " << message << '\n'; }

void report_input_error(std::ostream& out, const InputError& error) {
    report_error(out, error.what());
    out << "  " << error.input() << '\n';
    out << "  " << std::string(display_columns(error.input(), error.position()), ' ') << "^\n";
}

} // namespace qtutor::cli
