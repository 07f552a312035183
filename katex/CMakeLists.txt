# KaTeX (Debian's libjs-katex and fonts-katex), compiled into the program so
# that the HTML worksheets and answer keys carry it inline and render their
# math offline from any machine, without /usr/share at run time.
find_path(QTUTOR_KATEX_DIR NAMES katex.min.js katex.min.css
          PATHS /usr/share/javascript/katex PATH_SUFFIXES javascript/katex
          DOC "Folder with KaTeX's katex.min.js, katex.min.css and fonts/ (Debian: libjs-katex)")
if(QTUTOR_KATEX_DIR)
  find_file(QTUTOR_KATEX_JS katex.min.js PATHS "${QTUTOR_KATEX_DIR}" NO_DEFAULT_PATH)
  find_file(QTUTOR_KATEX_CSS katex.min.css PATHS "${QTUTOR_KATEX_DIR}" NO_DEFAULT_PATH)
  file(GLOB QTUTOR_KATEX_FONTS "${QTUTOR_KATEX_DIR}/fonts/*.woff2")
endif()
if(NOT QTUTOR_KATEX_DIR OR NOT QTUTOR_KATEX_JS OR NOT QTUTOR_KATEX_CSS OR NOT QTUTOR_KATEX_FONTS)
  message(FATAL_ERROR "KaTeX not found (katex.min.js, katex.min.css and fonts/*.woff2): the HTML sheets need it. "
                      "Install it with scripts/install-deps (Debian package libjs-katex), or set QTUTOR_KATEX_DIR "
                      "to a folder that holds those files.")
endif()
# The page puts the script inside <script>, where these would end it early.
file(READ "${QTUTOR_KATEX_JS}" katex_js)
string(TOLOWER "${katex_js}" katex_js)
string(FIND "${katex_js}" "</script" script_end)
string(FIND "${katex_js}" "<!--" comment_start)
if(NOT script_end EQUAL -1 OR NOT comment_start EQUAL -1)
  message(FATAL_ERROR "${QTUTOR_KATEX_JS} contains </script or <!--, so it cannot be inlined into a page")
endif()
unset(katex_js)
list(SORT QTUTOR_KATEX_FONTS)
message(STATUS "KaTeX: ${QTUTOR_KATEX_DIR}")

set(generated "${CMAKE_CURRENT_BINARY_DIR}/katex_files.cpp")
set(katex_files "${QTUTOR_KATEX_JS}" "${QTUTOR_KATEX_CSS}" ${QTUTOR_KATEX_FONTS})
add_custom_command(
  OUTPUT "${generated}"
  COMMAND "${CMAKE_COMMAND}" "-DBASE_DIR=${QTUTOR_KATEX_DIR}" "-DFILES=${katex_files}" "-DOUTPUT=${generated}"
          -DNAMESPACE=katex "-DHEADER=qtutor/katex/katex.hpp" -P "${PROJECT_SOURCE_DIR}/cmake/embed_binary_files.cmake"
  DEPENDS ${katex_files} "${PROJECT_SOURCE_DIR}/cmake/embed_binary_files.cmake"
  COMMENT "Embedding KaTeX"
  VERBATIM)

add_library(qtutor_katex STATIC "${generated}")
target_include_directories(qtutor_katex PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_features(qtutor_katex PUBLIC cxx_std_20)
