# The core as WebAssembly (src/qtutor/wasm): built once per test run by
# scripts/build-wasm (the fixture; skipped without em++, failed so in CI), then
# held to the native program (wasm_matches_native.sh).
add_executable(wasm_corpus wasm_corpus.cpp)
target_link_libraries(wasm_corpus PRIVATE qtutor_web qtutor_warnings)

add_test(NAME wasm_module COMMAND "${PROJECT_SOURCE_DIR}/scripts/build-wasm")
set_tests_properties(wasm_module PROPERTIES FIXTURES_SETUP wasm SKIP_RETURN_CODE 77 TIMEOUT 1800)
add_test(NAME wasm_matches_native
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/wasm_matches_native.sh" "$<TARGET_FILE:wasm_corpus>"
                 "$<TARGET_FILE:qtutor>" "${PROJECT_SOURCE_DIR}/build/wasm/src/qtutor/wasm/qtutor-core.js")
set_tests_properties(wasm_matches_native PROPERTIES FIXTURES_REQUIRED wasm SKIP_RETURN_CODE 77 TIMEOUT 600)
