cmake_minimum_required(VERSION 3.25)
project(qtutor VERSION 0.1.0 DESCRIPTION "Step-by-step worked-solution tutor for quaternion algebra" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(QTUTOR_BUILD_TESTS "Build the test suite" ON)
option(QTUTOR_WERROR "Treat warnings as errors" OFF)
option(QTUTOR_FUZZ "Build the libFuzzer harnesses (clang only; see scripts/fuzz)" OFF)
option(QTUTOR_BENCHMARKS "Build the Google Benchmark executables (benchmarks/, run by scripts/bench)" OFF)
option(QTUTOR_SANITIZE "Build every target with AddressSanitizer and UndefinedBehaviorSanitizer (the asan preset)" OFF)

# For every target, tests and the qtutor binary they run alike: the first
# report stops the program (a test cannot pass over it).
if(QTUTOR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # Under -fsanitize=null GCC does not take "a function's address is not null" as a
  # constant expression; the static_asserts that check tables for missing functions
  # are then left to the other builds, which compile the same tables.
  add_compile_definitions(QTUTOR_NULL_SANITIZER)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  # GCC's instrumentation makes -Wmaybe-uninitialized report std::regex and std::function falsely.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

option(QTUTOR_SANITIZE_THREAD "Build every target with ThreadSanitizer (the tsan preset; scripts/test-threads)" OFF)
if(QTUTOR_SANITIZE_THREAD)
  if(QTUTOR_SANITIZE)
    message(FATAL_ERROR "QTUTOR_SANITIZE and QTUTOR_SANITIZE_THREAD cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# Every target of ours links this to get the same warnings.
add_library(qtutor_warnings INTERFACE)
target_compile_options(qtutor_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 reports std::string copies as overlapping at -O2 (GCC bug 105329): a false positive.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(qtutor_warnings INTERFACE -Wno-restrict)
endif()
if(QTUTOR_WERROR)
  target_compile_options(qtutor_warnings INTERFACE -Werror)
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

# The WebAssembly module inside the native program, for `qtutor sheet --formats practice`
# (web-module/CMakeLists.txt): on where em++ is found, except under the sanitizers and
# the fuzzers (the module would cost their CI minutes and test nothing new there).
if(NOT EMSCRIPTEN)
  find_program(QTUTOR_EMXX_FOUND em++)
  if(QTUTOR_EMXX_FOUND AND NOT QTUTOR_SANITIZE AND NOT QTUTOR_SANITIZE_THREAD AND NOT QTUTOR_FUZZ)
    set(web_module_default ON)
  else()
    set(web_module_default OFF)
  endif()
  option(QTUTOR_WEB_MODULE "Build the WebAssembly module (scripts/build-wasm) into qtutor, for practice pages"
         ${web_module_default})
endif()

# Under emscripten's toolchain (the wasm preset) only the WebAssembly module is built.
if(EMSCRIPTEN)
  include(wasm)
  return()
endif()

find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(KainjowMustache REQUIRED)
find_package(Fccp REQUIRED)
find_package(Threads REQUIRED)
# Big integers under the exact numbers: Boost.Multiprecision, header-only (Debian libboost-dev),
# used by one file of core (math/integer.cpp), so core's headers still need only the standard library.
find_package(Boost 1.71 REQUIRED)
# Line editing and history at the `qtutor practice` prompt (Debian libedit-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(Libedit REQUIRED IMPORTED_TARGET libedit)

# One version for the whole program: qtutor/version.hpp, generated from PROJECT_VERSION.
configure_file(src/qtutor/version.hpp.in "${PROJECT_BINARY_DIR}/generated/qtutor/version.hpp" @ONLY)
add_library(qtutor_version INTERFACE)
target_include_directories(qtutor_version INTERFACE "${PROJECT_BINARY_DIR}/generated")

add_subdirectory(content)
add_subdirectory(templates)
add_subdirectory(katex)
add_subdirectory(web-module)
add_subdirectory(src/qtutor/core)
add_subdirectory(src/qtutor/catalog)
add_subdirectory(src/qtutor/render)
add_subdirectory(src/qtutor/cli)
add_subdirectory(src/qtutor/wasm)
add_subdirectory(fuzz)
if(QTUTOR_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(QTUTOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
