# The libFuzzer harnesses of every reader of outside input. Built only with
# clang and QTUTOR_FUZZ=ON (scripts/fuzz does both in its own build folder):
# core, render and cli are compiled again here with the fuzzer's coverage,
# AddressSanitizer and UndefinedBehaviorSanitizer, so that the other targets
# stay as they are.
if(NOT QTUTOR_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(WARNING "QTUTOR_FUZZ needs clang (libFuzzer); the fuzzers are not built with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

set(QTUTOR_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# <original>_fuzz: the library's own sources, definitions and dependencies,
# with our libraries among them replaced by their _fuzz copies.
function(qtutor_fuzz_library original)
  get_target_property(sources ${original} SOURCES)
  get_target_property(dir ${original} SOURCE_DIR)
  set(paths)
  foreach(source IN LISTS sources)
    if(IS_ABSOLUTE "${source}")
      list(APPEND paths "${source}")
    else()
      list(APPEND paths "${dir}/${source}")
    endif()
  endforeach()
  set(name ${original}_fuzz)
  add_library(${name} STATIC ${paths})
  target_include_directories(${name} PUBLIC "${PROJECT_SOURCE_DIR}/src")
  target_compile_features(${name} PUBLIC cxx_std_20)
  get_target_property(definitions ${original} COMPILE_DEFINITIONS)
  if(definitions)
    target_compile_definitions(${name} PRIVATE ${definitions})
  endif()
  get_target_property(libraries ${original} LINK_LIBRARIES)
  if(libraries)
    list(TRANSFORM libraries REPLACE "^(qtutor_core|qtutor_render|qtutor_cli)$" "\\1_fuzz")
    target_link_libraries(${name} PUBLIC ${libraries})
  endif()
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer-no-link ${QTUTOR_FUZZ_FLAGS})
endfunction()

qtutor_fuzz_library(qtutor_core)
qtutor_fuzz_library(qtutor_render)
qtutor_fuzz_library(qtutor_cli)

# One harness: fuzz/<name>_fuzzer.cpp on top of a _fuzz library. scripts/fuzz
# runs each on its seed corpus fuzz/corpus/<name> (and fuzz/dictionaries/<name>.dict).
set(QTUTOR_FUZZERS)
function(qtutor_fuzzer name library)
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_compile_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer ${QTUTOR_FUZZ_FLAGS})
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer ${QTUTOR_FUZZ_FLAGS})
  target_link_libraries(${name}_fuzzer PRIVATE ${library} qtutor_warnings)
  list(APPEND QTUTOR_FUZZERS ${name}_fuzzer)
  set(QTUTOR_FUZZERS ${QTUTOR_FUZZERS} PARENT_SCOPE)
endfunction()

qtutor_fuzzer(answer_reader qtutor_core_fuzz)
qtutor_fuzzer(solve qtutor_cli_fuzz)
qtutor_fuzzer(answer_key qtutor_render_fuzz)
qtutor_fuzzer(roster qtutor_cli_fuzz)
qtutor_fuzzer(answers_csv qtutor_cli_fuzz)

# `cmake --build build/fuzz --target fuzzers` builds them all.
add_custom_target(fuzzers DEPENDS ${QTUTOR_FUZZERS})
