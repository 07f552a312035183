#pragma once

#include <istream>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

namespace qtutor::cli {

// Whether standard input and standard output are both a terminal: then
// LineReader edits lines with libedit (which draws on the output).
bool on_terminal();

// Reads what the student types, one line at a time. On a terminal it uses
// libedit: the line can be edited (arrows, Ctrl-A/E, backspace) and earlier
// lines come back with Up. Otherwise it reads `in` with std::getline and
// echoes each line after the prompt, so that a transcript of piped input reads
// like the session. While it lives, Ctrl-C (SIGINT) ends the reading like the
// end of input instead of killing the program, and interrupted() says so.
class LineReader {
public:
    // `interactive`: use libedit on the process's terminal (stdin, stdout);
    // `in` and `out` are used otherwise. Throws qtutor::Error when libedit
    // cannot be set up on the terminal.
    LineReader(std::istream& in, std::ostream& out, bool interactive);
    ~LineReader();
    LineReader(const LineReader&) = delete;
    LineReader& operator=(const LineReader&) = delete;

    // The next line without its line end, after showing the prompt; nothing at
    // the end of the input (Ctrl-D on an empty line) or after Ctrl-C.
    std::optional<std::string> read(std::string_view prompt);

    // Whether Ctrl-C was pressed (reading stops from then on).
    bool interrupted() const;

    // Whether lines are edited with libedit (on a terminal).
    bool interactive() const { return m_editor != nullptr; }

    // The libedit state, only on a terminal (public for libedit's C callbacks).
    struct Editor;

private:
    std::istream& m_in;
    std::ostream& m_out;
    std::unique_ptr<Editor> m_editor;
};

} // namespace qtutor::cli
