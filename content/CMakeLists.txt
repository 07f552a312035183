# The chapter as data, compiled into the program so that qtutor runs from
# anywhere without its source tree.
set(QTUTOR_CONTENT_FILES
  mistakes.json
  phrases.json
  sections.json
)

set(generated "${CMAKE_CURRENT_BINARY_DIR}/content_files.cpp")
list(TRANSFORM QTUTOR_CONTENT_FILES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/" OUTPUT_VARIABLE content_paths)
add_custom_command(
  OUTPUT "${generated}"
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}" "-DFILES=${QTUTOR_CONTENT_FILES}"
          "-DOUTPUT=${generated}" -DNAMESPACE=content "-DHEADER=qtutor/content/content.hpp" -P "${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake"
  DEPENDS ${content_paths} "${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake"
  COMMENT "Embedding content/"
  VERBATIM)

add_library(qtutor_content STATIC "${generated}")
target_include_directories(qtutor_content PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_features(qtutor_content PUBLIC cxx_std_20)
