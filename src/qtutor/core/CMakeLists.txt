# core: exact numbers, types, expression tree, solvers, input reading. Standard library only.
set(QTUTOR_CORE_NUMBER_SOURCES
  angle.cpp
  exact.cpp
  expr.cpp
  kind.cpp
  matrix3.cpp
  number.cpp
  quaternion.cpp
  rational.cpp
  rotation.cpp
  trig.cpp
  vec3.cpp
)

set(QTUTOR_CORE_SOLVER_SOURCES
  solve.cpp
  solvers/angle_between.cpp
  solvers/answer.cpp
  solvers/conjugate.cpp
  solvers/dot.cpp
  solvers/exponential.cpp
  solvers/inverse.cpp
  solvers/linear_combination.cpp
  solvers/literals.cpp
  solvers/norm.cpp
  solvers/parts.cpp
  solvers/product.cpp
  solvers/rotate_vector.cpp
  solvers/rotation_matrix.cpp
  solvers/rotation_quaternion.cpp
)

set(QTUTOR_CORE_INPUT_SOURCES
  input_lexer.cpp
  input_parser.cpp
  problem_reader.cpp
)

set(QTUTOR_CORE_GENERATOR_SOURCES
  exercise_generator.cpp
  generator_spec.cpp
  random.cpp
  generators/algebra_generators.cpp
  generators/answer_check.cpp
  generators/draw_context.cpp
  generators/rotation_generators.cpp
  generators/section_selection.cpp
)

set(QTUTOR_CORE_CHECKING_SOURCES
  answer_checker.cpp
  answer_reader.cpp
  mistakes.cpp
  practice_session.cpp
)

add_library(qtutor_core STATIC ${QTUTOR_CORE_NUMBER_SOURCES} ${QTUTOR_CORE_SOLVER_SOURCES} ${QTUTOR_CORE_INPUT_SOURCES} ${QTUTOR_CORE_GENERATOR_SOURCES} ${QTUTOR_CORE_CHECKING_SOURCES})
target_include_directories(qtutor_core PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_compile_features(qtutor_core PUBLIC cxx_std_20)
target_link_libraries(qtutor_core PRIVATE qtutor_warnings)
