# The WebAssembly module (src/qtutor/wasm), compiled into the program for the
# practice pages (`qtutor sheet --formats practice`) as KaTeX is for the HTML
# pages. With QTUTOR_WEB_MODULE on, the native build runs scripts/build-wasm
# (the `wasm` preset, its binary folder build/wasm of the source tree, the one the
# wasm_module test builds, so that test finds nothing left to do) and embeds
# build/wasm/src/qtutor/wasm/qtutor-core.js; off, script() is empty and
# --formats practice is refused in one line.
add_library(qtutor_web_module STATIC web_module.cpp)
target_include_directories(qtutor_web_module PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_features(qtutor_web_module PUBLIC cxx_std_20)
target_link_libraries(qtutor_web_module PRIVATE qtutor_warnings)
if(NOT QTUTOR_WEB_MODULE)
  message(STATUS "WebAssembly module: not built (QTUTOR_WEB_MODULE off): no practice pages")
  return()
endif()
find_program(QTUTOR_EMXX em++ REQUIRED DOC "emscripten's C++ compiler (Debian: emscripten), for QTUTOR_WEB_MODULE")
message(STATUS "WebAssembly module: built by scripts/build-wasm into ${PROJECT_SOURCE_DIR}/build/wasm")

set(module_dir "${PROJECT_SOURCE_DIR}/build/wasm/src/qtutor/wasm")
# Always run: build-wasm is incremental (a no-op when nothing changed) and knows
# the module's sources. One job inside, since it runs as one job of this build;
# MAKEFLAGS of this make would mislead the wasm build's own make.
add_custom_target(qtutor_wasm_build
  COMMAND "${CMAKE_COMMAND}" -E env --unset=MAKEFLAGS --unset=MFLAGS --unset=MAKELEVEL QTUTOR_WASM_JOBS=1
          "${PROJECT_SOURCE_DIR}/scripts/build-wasm"
  BYPRODUCTS "${module_dir}/qtutor-core.js"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
  COMMENT "Building the WebAssembly module (scripts/build-wasm)"
  VERBATIM)

set(generated "${CMAKE_CURRENT_BINARY_DIR}/web_module_files.cpp")
add_custom_command(
  OUTPUT "${generated}"
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${module_dir}" -DFILES=qtutor-core.js "-DOUTPUT=${generated}"
          -DNAMESPACE=web_module "-DHEADER=qtutor/web_module/web_module.hpp" -P "${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake"
  DEPENDS "${module_dir}/qtutor-core.js" qtutor_wasm_build "${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake"
  COMMENT "Embedding the WebAssembly module"
  VERBATIM)
target_sources(qtutor_web_module PRIVATE "${generated}")
target_compile_definitions(qtutor_web_module PRIVATE QTUTOR_WEB_MODULE)
