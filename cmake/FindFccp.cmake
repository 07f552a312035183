# Finds Ben Strasser's header-only fast-cpp-csv-parser (Debian: libfccp-dev),
# which ships no CMake package of its own. Defines Fccp::Fccp.
find_path(Fccp_INCLUDE_DIR NAMES libfccp/csv.h)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Fccp REQUIRED_VARS Fccp_INCLUDE_DIR)
if(Fccp_FOUND AND NOT TARGET Fccp::Fccp)
  add_library(Fccp::Fccp INTERFACE IMPORTED)
  set_target_properties(Fccp::Fccp PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${Fccp_INCLUDE_DIR}")
endif()
mark_as_advanced(Fccp_INCLUDE_DIR)
