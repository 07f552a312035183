// The one C function the WebAssembly module exports; qtutor_api.js wraps it.
#include <string>

#include <emscripten/emscripten.h>

#include "qtutor/wasm/web_api.hpp"

// The response to a JSON request (web_api.hpp), as UTF-8 text the module owns
// until the next call: the caller copies it out at once (UTF8ToString).
extern "C" EMSCRIPTEN_KEEPALIVE const char* qtutor_call(const char* request) {
    static std::string response;
    response = qtutor::web::call(request);
    return response.c_str();
}
