# The WebAssembly build (the `wasm` preset, configured through emscripten's toolchain
# file): core, catalog and the part of render the browser API uses, then src/qtutor/wasm.
# The same sources as the native build; only the libraries the API needs, no tests.
#
# fmt, nlohmann-json and Boost.Multiprecision are Debian's headers from the host's
# /usr/include (fmt header-only). The toolchain file roots every search in emscripten's
# sysroot, and /usr/include itself cannot be on the include path (the host's C library
# would shadow emscripten's), so the three folders are linked into the build tree.
find_path(QTUTOR_HOST_INCLUDE_DIR NAMES boost/version.hpp fmt/format-inl.h nlohmann/json.hpp
          PATHS /usr/include NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH REQUIRED)
set(host_headers "${PROJECT_BINARY_DIR}/host-headers")
file(MAKE_DIRECTORY "${host_headers}")
foreach(folder boost fmt nlohmann)
  if(NOT EXISTS "${QTUTOR_HOST_INCLUDE_DIR}/${folder}")
    message(FATAL_ERROR "the wasm build needs ${QTUTOR_HOST_INCLUDE_DIR}/${folder} (scripts/install-deps)")
  endif()
  file(CREATE_LINK "${QTUTOR_HOST_INCLUDE_DIR}/${folder}" "${host_headers}/${folder}" SYMBOLIC)
endforeach()

add_library(Boost::headers INTERFACE IMPORTED)
set_target_properties(Boost::headers PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${host_headers}")
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
set_target_properties(nlohmann_json::nlohmann_json PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${host_headers}")
add_library(fmt::fmt INTERFACE IMPORTED)
set_target_properties(fmt::fmt PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${host_headers}"
                                          INTERFACE_COMPILE_DEFINITIONS FMT_HEADER_ONLY)

# Errors are exceptions everywhere in qtutor; emscripten turns them off by default.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)

configure_file(src/qtutor/version.hpp.in "${PROJECT_BINARY_DIR}/generated/qtutor/version.hpp" @ONLY)
add_library(qtutor_version INTERFACE)
target_include_directories(qtutor_version INTERFACE "${PROJECT_BINARY_DIR}/generated")

add_subdirectory(content)
add_subdirectory(src/qtutor/core)
add_subdirectory(src/qtutor/catalog)

# Of render, only what the API (src/qtutor/wasm/web_api.cpp) reaches; the list is render's own.
include("${PROJECT_SOURCE_DIR}/src/qtutor/render/sources.cmake")
list(TRANSFORM QTUTOR_RENDER_WEB_SOURCES PREPEND "${PROJECT_SOURCE_DIR}/src/qtutor/render/")
add_library(qtutor_render STATIC ${QTUTOR_RENDER_WEB_SOURCES})
target_link_libraries(qtutor_render PUBLIC qtutor_catalog qtutor_core nlohmann_json::nlohmann_json fmt::fmt
                      PRIVATE qtutor_version qtutor_warnings)

add_subdirectory(src/qtutor/wasm)
