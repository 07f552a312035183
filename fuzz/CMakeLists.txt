# The libFuzzer harness of the answer reader. Built only with clang and
# QTUTOR_FUZZ=ON (scripts/fuzz does both in its own build folder): the core is
# compiled again here with the fuzzer's coverage and AddressSanitizer and
# UndefinedBehaviorSanitizer, so that the other targets stay as they are.
if(NOT QTUTOR_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(WARNING "QTUTOR_FUZZ needs clang (libFuzzer); the fuzzer is not built with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

set(QTUTOR_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

get_target_property(core_sources qtutor_core SOURCES)
get_target_property(core_dir qtutor_core SOURCE_DIR)
list(TRANSFORM core_sources PREPEND "${core_dir}/")
add_library(qtutor_core_fuzz STATIC ${core_sources})
target_include_directories(qtutor_core_fuzz PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_compile_features(qtutor_core_fuzz PUBLIC cxx_std_20)
target_compile_options(qtutor_core_fuzz PRIVATE -fsanitize=fuzzer-no-link ${QTUTOR_FUZZ_FLAGS})
target_link_libraries(qtutor_core_fuzz PRIVATE qtutor_warnings)

add_executable(answer_reader_fuzzer answer_reader_fuzzer.cpp)
target_compile_options(answer_reader_fuzzer PRIVATE -fsanitize=fuzzer ${QTUTOR_FUZZ_FLAGS})
target_link_options(answer_reader_fuzzer PRIVATE -fsanitize=fuzzer ${QTUTOR_FUZZ_FLAGS})
target_link_libraries(answer_reader_fuzzer PRIVATE qtutor_core_fuzz qtutor_warnings)
