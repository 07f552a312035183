find_package(GTest REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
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
add_executable(test_core ${QTUTOR_TEST_CORE_SOURCES} ${QTUTOR_TEST_CORE_SOLVER_SOURCES} ${QTUTOR_TEST_CORE_INPUT_SOURCES} ${QTUTOR_TEST_CORE_GENERATOR_SOURCES})
target_include_directories(test_core PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(test_core PRIVATE qtutor_core Eigen3::Eigen GTest::gtest_main qtutor_warnings)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)
