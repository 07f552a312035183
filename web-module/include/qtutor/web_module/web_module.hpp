#pragma once

#include <string_view>

namespace qtutor::web_module {

// The WebAssembly module of the core (build/wasm/src/qtutor/wasm/qtutor-core.js,
// which scripts/build-wasm writes: the module embedded, createQtutorCore()),
// compiled into the program for the practice pages, to inline into a page's
// <script>. Empty when the program was built without it (QTUTOR_WEB_MODULE off).
// Throws std::logic_error when the script contains "</script" or "<!--" and so
// cannot be inlined (a broken build, checked once).
std::string_view script();

} // namespace qtutor::web_module
