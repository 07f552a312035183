# cli: one file per subcommand; main.cpp only wires them. Adds CLI11.
set(QTUTOR_CLI_SOURCES
  app.cpp
  check_command.cpp
  csv_rows.cpp
  error_report.cpp
  grade_command.cpp
  input_text.cpp
  line_reader.cpp
  output_files.cpp
  pdf_compiler.cpp
  practice_command.cpp
  progress.cpp
  roster.cpp
  sheet_command.cpp
  sheet_plan.cpp
  solve_command.cpp
)

add_library(qtutor_cli STATIC ${QTUTOR_CLI_SOURCES})
target_link_libraries(qtutor_cli PUBLIC qtutor_render CLI11::CLI11 PRIVATE Fccp::Fccp PkgConfig::Libedit Threads::Threads qtutor_version qtutor_warnings)

add_executable(qtutor main.cpp)
target_link_libraries(qtutor PRIVATE qtutor_cli qtutor_warnings)
