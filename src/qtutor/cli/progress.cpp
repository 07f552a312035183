#include "qtutor/cli/progress.hpp"

#include <cstdio>

#include <fmt/format.h>
#include <unistd.h>

namespace qtutor::cli {

namespace {
using namespace std::chrono_literals;
}

Progress::Progress(std::size_t total, bool quiet)
    : m_total(total), m_quiet(quiet), m_terminal(::isatty(STDERR_FILENO) != 0),
      m_start(std::chrono::steady_clock::now()), m_last(m_start) {}

void Progress::advance(std::string_view label) {
    ++m_done;
    if (m_quiet) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - m_start < 500ms) return;
    if (!m_terminal && m_shown && now - m_last < 1s && m_done != m_total) return;
    m_last = now;
    m_shown = true;
    const std::string line = fmt::format("qtutor: {}/{} ({})", m_done, m_total, label);
    if (m_terminal) {
        fmt::print(stderr, "\r\033[K{}", line);
    } else {
        fmt::print(stderr, "{}\n", line);
    }
    std::fflush(stderr);
}

void Progress::done(std::string_view message) {
    if (m_quiet) return;
    if (m_shown && m_terminal) fmt::print(stderr, "\r\033[K");
    fmt::print(stderr, "qtutor: {}\n", message);
}

} // namespace qtutor::cli
