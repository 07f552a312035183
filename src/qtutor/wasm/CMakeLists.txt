# wasm: the API of the WebAssembly module (web_api: JSON in, JSON out), above render
# as cli is. Built natively too, so that the tests hold the module to the native program;
# under emscripten (cmake/wasm.cmake) it also links the module, qtutor-core.js.
add_library(qtutor_web STATIC web_api.cpp)
target_link_libraries(qtutor_web PUBLIC qtutor_render PRIVATE qtutor_warnings)

if(EMSCRIPTEN)
  # One file that loads in a browser page and in node: the module embedded
  # (SINGLE_FILE), a factory createQtutorCore() that resolves to the module with
  # qtutor_api.js's functions. Memory grows for long keys; no file system is needed.
  add_executable(qtutor_core_wasm wasm_exports.cpp)
  set_target_properties(qtutor_core_wasm PROPERTIES OUTPUT_NAME qtutor-core SUFFIX ".js")
  target_link_libraries(qtutor_core_wasm PRIVATE qtutor_web qtutor_warnings)
  target_link_options(qtutor_core_wasm PRIVATE
    "SHELL:-s MODULARIZE=1" "SHELL:-s EXPORT_NAME=createQtutorCore" "SHELL:-s SINGLE_FILE=1"
    "SHELL:-s ALLOW_MEMORY_GROWTH=1" "SHELL:-s ENVIRONMENT=web,worker,node" "SHELL:-s FILESYSTEM=0"
    "SHELL:-s EXPORTED_FUNCTIONS=_qtutor_call,_malloc,_free"
    "SHELL:--post-js ${CMAKE_CURRENT_SOURCE_DIR}/qtutor_api.js")
  set_property(TARGET qtutor_core_wasm APPEND PROPERTY LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/qtutor_api.js")
endif()
