find_package(GTest REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(valijson REQUIRED)
include(GoogleTest)

# One executable per layer.
set(QTUTOR_TEST_CORE_SOURCES
  core/test_crosscheck_eigen.cpp
  core/test_exact.cpp
  core/test_properties.cpp
)
set(QTUTOR_TEST_CORE_SOLVER_SOURCES
  core/test_chapter_examples.cpp
)
set(QTUTOR_TEST_CORE_INPUT_SOURCES
  core/test_input_parser.cpp
  core/test_problem_reader.cpp
)
set(QTUTOR_TEST_CORE_GENERATOR_SOURCES
  core/test_generators.cpp
  core/test_random.cpp
)
set(QTUTOR_TEST_CORE_CHECKING_SOURCES
  core/test_answer_checker.cpp
  core/test_answer_reader.cpp
  core/test_mistakes.cpp
)
add_executable(test_core ${QTUTOR_TEST_CORE_SOURCES} ${QTUTOR_TEST_CORE_SOLVER_SOURCES} ${QTUTOR_TEST_CORE_INPUT_SOURCES} ${QTUTOR_TEST_CORE_GENERATOR_SOURCES} ${QTUTOR_TEST_CORE_CHECKING_SOURCES})
target_include_directories(test_core PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(test_core PRIVATE qtutor_core Eigen3::Eigen GTest::gtest_main qtutor_warnings)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)

set(QTUTOR_TEST_RENDER_SOURCES
  render/test_printers.cpp
  render/test_render_solved.cpp
  render/test_solution_render.cpp
)
add_executable(test_render ${QTUTOR_TEST_RENDER_SOURCES})
target_include_directories(test_render PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(test_render PRIVATE qtutor_render GTest::gtest_main qtutor_warnings)
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60)

# The real content/sections.json: parsed, validated, and in step with the core tests' mirror.
add_executable(test_content render/test_content_catalog.cpp render/test_mistake_catalog.cpp)
target_include_directories(test_content PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(test_content PRIVATE qtutor_render qtutor_content GTest::gtest_main qtutor_warnings)
gtest_discover_tests(test_content DISCOVERY_TIMEOUT 60)

# The command line as users run it: the real binary, in a child process.
set(QTUTOR_TEST_CLI_SOURCES
  cli/test_chapter_golden.cpp
  cli/test_check_command.cpp
  cli/test_grade_command.cpp
  cli/test_output_files.cpp
  cli/test_sheet_command.cpp
  cli/test_solve_command.cpp
  support/run_process.cpp
)
add_executable(test_cli ${QTUTOR_TEST_CLI_SOURCES})
target_include_directories(test_cli PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(test_cli PRIVATE "QTUTOR_BINARY=\"$<TARGET_FILE:qtutor>\""
                                           "QTUTOR_TEST_DATA_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/data\""
                                           "QTUTOR_SCHEMA_DIR=\"${PROJECT_SOURCE_DIR}/schemas\"")
target_link_libraries(test_cli PRIVATE qtutor_cli valijson GTest::gtest_main qtutor_warnings)
add_dependencies(test_cli qtutor)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60)

# The documents of a sheet: prompts, worksheets and answer keys in Markdown and
# LaTeX (compiled with pdflatex when it is installed), the JSON answer key
# against its schema.
find_package(valijson REQUIRED)
set(QTUTOR_TEST_DOCUMENTS_SOURCES
  render/test_answer_key_json.cpp
  render/test_prompt_renderer.cpp
  render/test_sheet_documents.cpp
  support/latex_compile.cpp
  support/run_process.cpp
)
add_executable(test_documents ${QTUTOR_TEST_DOCUMENTS_SOURCES})
target_include_directories(test_documents PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(test_documents PRIVATE "QTUTOR_SCHEMA_DIR=\"${PROJECT_SOURCE_DIR}/schemas\"")
target_link_libraries(test_documents PRIVATE qtutor_render valijson GTest::gtest_main qtutor_warnings)
gtest_discover_tests(test_documents DISCOVERY_TIMEOUT 60)
