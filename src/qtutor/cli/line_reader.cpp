#include "qtutor/cli/line_reader.hpp"

#include <cerrno>
#include <clocale>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cwchar>

#include <histedit.h>
#include <unistd.h>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/render/text/text_width.hpp"

namespace qtutor::cli {

namespace {

volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void on_interrupt(int) { g_interrupted = 1; }

// libedit's way of reading a character, but one that gives up when Ctrl-C was
// pressed: the built-in one retries a read that a signal interrupted, which
// would leave the student waiting at a prompt that ignores Ctrl-C. Bytes are
// decoded as the locale says (UTF-8: √, −, ° are typed as one character).
extern "C" int read_character(EditLine*, wchar_t* c) {
    std::mbstate_t state{};
    while (true) {
        char byte = 0;
        const ssize_t n = ::read(STDIN_FILENO, &byte, 1);
        if (n == 0) return 0; // end of input
        if (n < 0) {
            if (errno == EINTR && !g_interrupted) continue;
            return -1;
        }
        const std::size_t r = std::mbrtowc(c, &byte, 1, &state);
        if (r == static_cast<std::size_t>(-2)) continue; // more bytes of this character to come
        if (r == static_cast<std::size_t>(-1)) {
            *c = L'?'; // not a character of the locale: shown as '?', the checker then says it cannot read it
            state = std::mbstate_t{};
        }
        return 1;
    }
}

extern "C" char* prompt_text(EditLine* el);

} // namespace

struct LineReader::Editor {
    EditLine* el = nullptr;
    History* history = nullptr;
    std::string prompt;
};

namespace {

extern "C" char* prompt_text(EditLine* el) {
    void* data = nullptr;
    el_get(el, EL_CLIENTDATA, &data);
    return const_cast<char*>(static_cast<LineReader::Editor*>(data)->prompt.c_str());
}

struct sigaction g_previous_interrupt {};

// Lines hold UTF-8 when the locale can: the environment's, else C.UTF-8.
void use_utf8_locale() {
    std::setlocale(LC_CTYPE, "");
    if (MB_CUR_MAX == 1) std::setlocale(LC_CTYPE, "C.UTF-8");
}

} // namespace

bool on_terminal() { return ::isatty(STDIN_FILENO) == 1 && ::isatty(STDOUT_FILENO) == 1; }

LineReader::LineReader(std::istream& in, std::ostream& out, bool interactive) : m_in(in), m_out(out) {
    g_interrupted = 0;
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0; // no SA_RESTART: a read in progress returns EINTR
    sigaction(SIGINT, &action, &g_previous_interrupt);
    if (!interactive) return;

    use_utf8_locale();
    auto editor = std::make_unique<Editor>();
    editor->el = el_init("qtutor", stdin, stdout, stderr);
    if (editor->el == nullptr) throw Error("cannot set up line editing on this terminal");
    editor->history = history_init();
    if (editor->history != nullptr) {
        HistEvent event;
        history(editor->history, &event, H_SETSIZE, 500);
        history(editor->history, &event, H_SETUNIQUE, 1);
        el_set(editor->el, EL_HIST, history, editor->history);
    }
    el_set(editor->el, EL_EDITOR, "emacs");
    el_set(editor->el, EL_CLIENTDATA, static_cast<void*>(editor.get()));
    el_set(editor->el, EL_PROMPT, prompt_text);
    el_set(editor->el, EL_GETCFN, read_character);
    el_source(editor->el, nullptr); // the student's ~/.editrc, if any (bind -v for vi keys)
    m_editor = std::move(editor);
}

LineReader::~LineReader() {
    if (m_editor) {
        el_end(m_editor->el);
        if (m_editor->history != nullptr) history_end(m_editor->history);
    }
    sigaction(SIGINT, &g_previous_interrupt, nullptr);
}

bool LineReader::interrupted() const { return g_interrupted != 0; }

std::optional<std::string> LineReader::read(std::string_view prompt) {
    if (g_interrupted) return std::nullopt;
    if (m_editor) {
        m_out.flush();
        std::fflush(stdout);
        m_editor->prompt = std::string(prompt);
        int count = 0;
        const char* line = el_gets(m_editor->el, &count);
        if (line == nullptr || count <= 0 || g_interrupted) {
            // Leave the terminal at the start of a fresh line for what follows.
            std::fputs("\n", stdout);
            std::fflush(stdout);
            return std::nullopt;
        }
        std::string text(line, static_cast<std::size_t>(count));
        while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
        if (m_editor->history != nullptr && text.find_first_not_of(" \t") != std::string::npos) {
            HistEvent event;
            history(m_editor->history, &event, H_ENTER, text.c_str());
        }
        return text;
    }
    m_out << prompt;
    std::string text;
    if (!std::getline(m_in, text) || g_interrupted) {
        m_out << '\n';
        m_out.flush();
        return std::nullopt;
    }
    if (!text.empty() && text.back() == '\r') text.pop_back();
    m_out << terminal_text(text) << '\n'; // the transcript shows control characters escaped
    return text;
}

} // namespace qtutor::cli
