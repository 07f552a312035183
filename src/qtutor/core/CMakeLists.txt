# core: exact numbers, types, expression tree, solvers, input reading, generators,
# checking and practice. The standard library only, and in one source file (math/integer.cpp)
# Boost.Multiprecision's header-only big integers. One list per folder (doc/ARCHITECTURE.md).
set(QTUTOR_CORE_BASE_SOURCES
  base/random.cpp
  base/utf8.cpp
)

set(QTUTOR_CORE_MATH_SOURCES
  math/angle.cpp
  math/exact.cpp
  math/integer.cpp
  math/matrix3.cpp
  math/number.cpp
  math/quaternion.cpp
  math/rational.cpp
  math/rotation.cpp
  math/trig.cpp
  math/vec3.cpp
)

set(QTUTOR_CORE_MODEL_SOURCES
  model/expr.cpp
  model/kind.cpp
)

# The behaviour of each kind, one row per kind (kinds/kind_registry.hpp).
set(QTUTOR_CORE_KINDS_SOURCES
  kinds/kind_registry.cpp
)

set(QTUTOR_CORE_SOLVE_SOURCES
  solve/solve.cpp
  solve/angle_between.cpp
  solve/answer.cpp
  solve/conjugate.cpp
  solve/dot.cpp
  solve/exponential.cpp
  solve/inverse.cpp
  solve/kind_solvers.cpp
  solve/linear_combination.cpp
  solve/literals.cpp
  solve/norm.cpp
  solve/parts.cpp
  solve/product.cpp
  solve/rotate_vector.cpp
  solve/rotation_matrix.cpp
  solve/rotation_quaternion.cpp
  solve/compose.cpp
  solve/units.cpp
  solve/from_matrix.cpp
  solve/axis_angle.cpp
)

set(QTUTOR_CORE_INPUT_SOURCES
  input/answer_reader.cpp
  input/expression_parser.cpp
  input/input_lexer.cpp
  input/input_parser.cpp
  input/problem_reader.cpp
  input/written_answer.cpp
)

set(QTUTOR_CORE_GENERATE_SOURCES
  generate/exercise_generator.cpp
  generate/exercise_size.cpp
  generate/generator_spec.cpp
  generate/algebra_generators.cpp
  generate/draw_context.cpp
  generate/rotation_generators.cpp
  generate/section_selection.cpp
  generate/exercise_points.cpp
  generate/solved_exercises.cpp
)

set(QTUTOR_CORE_CHECK_SOURCES
  check/answer_checker.cpp
  check/mistakes.cpp
)

set(QTUTOR_CORE_PRACTICE_SOURCES
  practice/practice_session.cpp
)

add_library(qtutor_core STATIC ${QTUTOR_CORE_BASE_SOURCES} ${QTUTOR_CORE_MATH_SOURCES} ${QTUTOR_CORE_MODEL_SOURCES}
            ${QTUTOR_CORE_KINDS_SOURCES} ${QTUTOR_CORE_SOLVE_SOURCES} ${QTUTOR_CORE_INPUT_SOURCES} ${QTUTOR_CORE_GENERATE_SOURCES}
            ${QTUTOR_CORE_CHECK_SOURCES} ${QTUTOR_CORE_PRACTICE_SOURCES})
target_include_directories(qtutor_core PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_compile_features(qtutor_core PUBLIC cxx_std_20)
target_link_libraries(qtutor_core PRIVATE qtutor_warnings Boost::headers)
