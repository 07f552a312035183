#pragma once

#include <chrono>
#include <cstddef>
#include <string_view>

namespace qtutor::cli {

// A progress line on stderr for work that takes more than a moment: silent for
// the first half second, then "qtutor: 12/30 (s12)" — rewritten in place on a
// terminal, at most one line a second elsewhere.
class Progress {
public:
    Progress(std::size_t total, bool quiet);

    // One more unit of work is done; `label` names it.
    void advance(std::string_view label);
    // Ends the progress line and prints the closing message (unless quiet).
    void done(std::string_view message);

private:
    std::size_t m_total;
    std::size_t m_done = 0;
    bool m_quiet;
    bool m_terminal;
    bool m_shown = false;
    std::chrono::steady_clock::time_point m_start;
    std::chrono::steady_clock::time_point m_last;
};

} // namespace qtutor::cli
