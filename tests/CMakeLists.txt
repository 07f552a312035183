find_package(GTest REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(valijson REQUIRED)
include(GoogleTest)

# One executable per layer.
set(QTUTOR_TEST_CORE_SOURCES
  core/test_crosscheck_eigen.cpp
  core/test_exact.cpp
  core/test_integer.cpp
  core/test_kind_registry.cpp
  core/test_properties.cpp
  core/test_utf8.cpp
)
set(QTUTOR_TEST_CORE_SOLVER_SOURCES
  core/test_chapter_algebra.cpp
  core/test_chapter_errors.cpp
  core/test_chapter_rotations.cpp
  core/test_chapter_units_compose.cpp
  core/test_chapter_from_matrix.cpp
  core/test_chapter_axis_angle.cpp
)
set(QTUTOR_TEST_CORE_INPUT_SOURCES
  core/test_input_parser.cpp
  core/test_problem_reader.cpp
)
set(QTUTOR_TEST_CORE_GENERATOR_SOURCES
  core/test_random.cpp
)
set(QTUTOR_TEST_CORE_CHECKING_SOURCES
  core/test_answer_checker.cpp
  core/test_answer_reader.cpp
)
add_executable(test_core ${QTUTOR_TEST_CORE_SOURCES} ${QTUTOR_TEST_CORE_SOLVER_SOURCES} ${QTUTOR_TEST_CORE_INPUT_SOURCES} ${QTUTOR_TEST_CORE_GENERATOR_SOURCES} ${QTUTOR_TEST_CORE_CHECKING_SOURCES})
target_include_directories(test_core PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(test_core PRIVATE qtutor_core Eigen3::Eigen GTest::gtest_main qtutor_warnings)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)

# The core tests that draw exercises, from the real content/sections.json as the
# program reads it (the catalog library), not from a copy kept by hand.
set(QTUTOR_TEST_CORE_CONTENT_SOURCES
  core/test_exercise_points.cpp
  core/test_generators.cpp
  core/test_mistakes.cpp
  core/test_practice_session.cpp
  core/test_solve_answer.cpp
)
add_executable(test_core_content ${QTUTOR_TEST_CORE_CONTENT_SOURCES})
target_include_directories(test_core_content PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(test_core_content PRIVATE qtutor_core qtutor_catalog GTest::gtest_main qtutor_warnings)
gtest_discover_tests(test_core_content DISCOVERY_TIMEOUT 60)

set(QTUTOR_TEST_RENDER_SOURCES
  render/test_decimal_answers.cpp
  render/test_fair_check.cpp
  render/test_level_caps.cpp
  render/test_practice_text.cpp
  render/test_printers.cpp
  render/test_render_solved.cpp
  render/test_solution_render.cpp
  render/test_text_safety.cpp
)
add_executable(test_render ${QTUTOR_TEST_RENDER_SOURCES})
target_include_directories(test_render PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(test_render PRIVATE qtutor_render GTest::gtest_main qtutor_warnings)
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60)

# The real content/sections.json: parsed and validated.
add_executable(test_content catalog/test_content_catalog.cpp catalog/test_mistake_catalog.cpp catalog/test_word_problems.cpp)
target_include_directories(test_content PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(test_content PRIVATE qtutor_render qtutor_content GTest::gtest_main qtutor_warnings)
gtest_discover_tests(test_content DISCOVERY_TIMEOUT 60)

# The command line as users run it: the real binary, in a child process.
set(QTUTOR_TEST_CLI_SOURCES
  cli/test_chapter_golden.cpp
  cli/test_check_command.cpp
  cli/test_grade_command.cpp
  cli/test_units_compose_command.cpp
  cli/test_from_matrix_command.cpp
  cli/test_word_problems_command.cpp
  cli/test_axis_angle_command.cpp
  cli/test_hostile_inputs.cpp
  cli/test_input_limits.cpp
  cli/test_output_files.cpp
  cli/test_output_safety.cpp
  cli/test_practice_command.cpp
  cli/test_sheet_command.cpp
  cli/test_sheet_plan.cpp
  cli/test_sheet_scripts.cpp
  cli/test_solve_command.cpp
  support/run_process.cpp
  support/scratch_folder.cpp
)
add_executable(test_cli ${QTUTOR_TEST_CLI_SOURCES})
target_include_directories(test_cli PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(test_cli PRIVATE "QTUTOR_BINARY=\"$<TARGET_FILE:qtutor>\""
                                           "QTUTOR_TEST_DATA_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/data\""
                                           "QTUTOR_SCHEMA_DIR=\"${PROJECT_SOURCE_DIR}/schemas\"")
target_link_libraries(test_cli PRIVATE qtutor_cli valijson GTest::gtest_main qtutor_warnings)
add_dependencies(test_cli qtutor)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60)

# `qtutor practice` in a real terminal: tmux, send-keys and capture-pane (skips
# without tmux, fails so in CI).
add_test(NAME practice_tmux COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli/practice_tmux_test.sh" "$<TARGET_FILE:qtutor>")
set_tests_properties(practice_tmux PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# The documents of a sheet: prompts, worksheets and answer keys in Markdown and
# LaTeX (compiled with pdflatex when it is installed), the JSON answer key
# against its schema.
find_package(valijson REQUIRED)
set(QTUTOR_TEST_DOCUMENTS_SOURCES
  render/test_answer_key_json.cpp
  render/test_homework_page.cpp
  render/test_html_documents.cpp
  render/test_matrix_spacing.cpp
  render/test_prompt_renderer.cpp
  render/test_sheet_documents.cpp
  render/test_sheet_job.cpp
  support/latex_compile.cpp
  support/run_process.cpp
  support/scratch_folder.cpp
)
add_executable(test_documents ${QTUTOR_TEST_DOCUMENTS_SOURCES})
target_include_directories(test_documents PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(test_documents PRIVATE "QTUTOR_SCHEMA_DIR=\"${PROJECT_SOURCE_DIR}/schemas\"")
target_link_libraries(test_documents PRIVATE qtutor_render qtutor_web_module valijson GTest::gtest_main qtutor_warnings)
gtest_discover_tests(test_documents DISCOVERY_TIMEOUT 60)

# The HTML answer key as a reader sees it: the real binary writes it, headless
# Chromium (Debian's chromium) loads it from disk and runs its KaTeX; the test
# reads the rendered DOM and keeps a screenshot in artifacts/ of the build tree.
add_executable(test_html_browser cli/test_html_browser.cpp support/latex_compile.cpp support/run_process.cpp
                                 support/scratch_folder.cpp)
target_include_directories(test_html_browser PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(test_html_browser PRIVATE "QTUTOR_BINARY=\"$<TARGET_FILE:qtutor>\""
                                                     "QTUTOR_ARTIFACT_DIR=\"${CMAKE_BINARY_DIR}/artifacts\""
                                                     "QTUTOR_WEB_MODULE_BUILT=$<BOOL:${QTUTOR_WEB_MODULE}>")
target_link_libraries(test_html_browser PRIVATE GTest::gtest_main qtutor_warnings)
add_dependencies(test_html_browser qtutor)
gtest_discover_tests(test_html_browser DISCOVERY_TIMEOUT 60)

# moodle.xml as Moodle's import reads it, parsed with pugixml (a test-only
# dependency): the writer's questions against fresh solves and the checker, and
# `qtutor sheet --formats moodle` on the real binary (xmllint when installed);
# and through the port of Moodle's xmlize (libxml2's push parser, as PHP's
# ext/xml) and of its cloze reader (Moodle's regular expressions in PCRE2, as
# PHP's preg_match): support/moodle_import.
find_package(pugixml REQUIRED)
find_package(LibXml2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PCRE2 REQUIRED IMPORTED_TARGET libpcre2-8)
add_executable(test_moodle render/test_moodle_xml.cpp render/test_moodle_import.cpp cli/test_sheet_moodle.cpp
                           support/moodle_import.cpp support/run_process.cpp support/scratch_folder.cpp)
target_include_directories(test_moodle PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(test_moodle PRIVATE "QTUTOR_BINARY=\"$<TARGET_FILE:qtutor>\"")
target_link_libraries(test_moodle PRIVATE qtutor_render pugixml::pugixml LibXml2::LibXml2 PkgConfig::PCRE2
                                          GTest::gtest_main qtutor_warnings)
add_dependencies(test_moodle qtutor)
gtest_discover_tests(test_moodle DISCOVERY_TIMEOUT 60)

# The rotation pictures (issue 6.3): the SVG parsed with pugixml, the vector
# after the turn against Eigen, SVG and TikZ against each other, the LaTeX key
# compiled with pdflatex, and `qtutor sheet` with and without --no-pictures on
# the real binary.
find_package(pugixml REQUIRED)
add_executable(test_pictures render/test_rotation_picture.cpp cli/test_sheet_pictures.cpp support/latex_compile.cpp
                             support/run_process.cpp support/scratch_folder.cpp)
target_include_directories(test_pictures PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(test_pictures PRIVATE "QTUTOR_BINARY=\"$<TARGET_FILE:qtutor>\"")
target_link_libraries(test_pictures PRIVATE qtutor_render pugixml::pugixml Eigen3::Eigen GTest::gtest_main qtutor_warnings)
add_dependencies(test_pictures qtutor)
gtest_discover_tests(test_pictures DISCOVERY_TIMEOUT 60)

# The JSON key of every level and sheet kind against schemas/answer-key.v1.schema.json
# with two validators that share no code with valijson nor with each other:
# python3-jsonschema and ajv-cli in strict mode. ajv comes from npm (test-time
# only): the fixture runs `npm ci` into the build tree when node_modules is
# missing or older than the committed lock file.
set(QTUTOR_NPM_DIR "${CMAKE_CURRENT_BINARY_DIR}/schema-tools")
configure_file(schema/package.json "${QTUTOR_NPM_DIR}/package.json" COPYONLY)
configure_file(schema/package-lock.json "${QTUTOR_NPM_DIR}/package-lock.json" COPYONLY)
add_test(NAME schema_tools_npm_ci COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/schema/npm_ci.sh" "${QTUTOR_NPM_DIR}")
set_tests_properties(schema_tools_npm_ci PROPERTIES FIXTURES_SETUP schema_tools SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME schema_validators COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_keys.sh" "$<TARGET_FILE:qtutor>"
                                        "${PROJECT_SOURCE_DIR}/schemas/answer-key.v1.schema.json" "${QTUTOR_NPM_DIR}"
                                        "${PROJECT_SOURCE_DIR}/examples/roster.csv")
set_tests_properties(schema_validators PROPERTIES FIXTURES_REQUIRED schema_tools SKIP_RETURN_CODE 77 TIMEOUT 300)

# The Markdown worksheets, answer keys and class keys of every section and level
# through other tools: pandoc to HTML and cmark-gfm on every file, the KaTeX the
# HTML pages embed on every math span, pandoc to PDF (pdflatex) on one sample.
add_test(NAME markdown_tools COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/markdown/markdown_tools.sh" "$<TARGET_FILE:qtutor>"
                                     "${QTUTOR_KATEX_JS}")
set_tests_properties(markdown_tools PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# The practice page in a real browser (Debian's chromium through Selenium and
# chromedriver, from file://): every exercise of a sheet of every section against
# `qtutor check` and `qtutor solve`. Only with the module in the program.
# Debian's python3, which has Debian's python3-selenium (a python3 of pyenv's has not).
if(QTUTOR_WEB_MODULE)
  find_program(QTUTOR_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT QTUTOR_DEBIAN_PYTHON)
    set(QTUTOR_DEBIAN_PYTHON python3)
  endif()
  add_test(NAME practice_page_browser
           COMMAND "${QTUTOR_DEBIAN_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/practice_page_test.py" "$<TARGET_FILE:qtutor>")
  set_tests_properties(practice_page_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # The HTML worksheet as homework: two students' pages in one browser, answers typed,
  # kept and downloaded as CSV, graded by `qtutor grade` as `qtutor check` judges them.
  add_test(NAME homework_page_browser
           COMMAND "${QTUTOR_DEBIAN_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/browser/homework_page_test.py" "$<TARGET_FILE:qtutor>")
  set_tests_properties(homework_page_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# The WebAssembly module against the native program (tests/wasm/CMakeLists.txt).
add_subdirectory(wasm)
