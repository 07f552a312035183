#include "qtutor/cli/error_report.hpp"

#include "qtutor/render/text/text_width.hpp"

namespace qtutor::cli {

// Messages quote what the user gave (ids, names, answers): shown safe for a terminal.
void report_error(std::ostream& out, std::string_view message) {
    out << "qtutor: error: " << terminal_text(message) << '\n';
}

void report_input_error(std::ostream& out, const InputError& error) {
    report_error(out, error.what());
    out << text_with_caret(error.input(), error.position());
}

} // namespace qtutor::cli
