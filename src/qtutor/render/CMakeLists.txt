# render: printers of the expression tree and document renderers. Adds fmt and kainjow mustache.
set(QTUTOR_RENDER_TEXT_SOURCES
  text/csv_text.cpp
  text/file_name.cpp
  text/html_text.cpp
  text/latex_text.cpp
  text/text_width.cpp
)

set(QTUTOR_RENDER_PRINT_SOURCES
  print/answer_display.cpp
  print/expr_printer.cpp
  print/latex_printer.cpp
  print/linear_printer.cpp
  print/number_layout.cpp
  print/print_support.cpp
)

set(QTUTOR_RENDER_SOLUTION_SOURCES
  solution/html_renderer.cpp
  solution/json_renderer.cpp
  solution/latex_renderer.cpp
  solution/markdown_renderer.cpp
  solution/prompt_renderer.cpp
  solution/text_renderer.cpp
)

set(QTUTOR_RENDER_PICTURE_SOURCES
  picture/rotation_picture.cpp
  picture/sheet_pictures.cpp
  picture/svg_picture.cpp
  picture/tikz_picture.cpp
)

set(QTUTOR_RENDER_SHEET_SOURCES
  sheet/item_section.cpp
  sheet/katex_assets.cpp
  sheet/moodle_xml.cpp
  sheet/sheet_documents.cpp
  sheet/sheet_job.cpp
  sheet/sheet_sink.cpp
  sheet/template_set.cpp
)

set(QTUTOR_RENDER_KEY_SOURCES
  key/answer_key.cpp
  key/answer_key_json.cpp
  key/answer_key_reader.cpp
  key/key_fields.cpp
  key/key_verification.cpp
)

set(QTUTOR_RENDER_REPORT_SOURCES
  report/check_report.cpp
  report/grade_book.cpp
  report/grade_report.cpp
)

set(QTUTOR_RENDER_PRACTICE_SOURCES
  practice/practice_log.cpp
  practice/practice_text.cpp
)

add_library(qtutor_render STATIC ${QTUTOR_RENDER_TEXT_SOURCES} ${QTUTOR_RENDER_PRINT_SOURCES} ${QTUTOR_RENDER_SOLUTION_SOURCES}
            ${QTUTOR_RENDER_PICTURE_SOURCES} ${QTUTOR_RENDER_SHEET_SOURCES} ${QTUTOR_RENDER_KEY_SOURCES}
            ${QTUTOR_RENDER_REPORT_SOURCES} ${QTUTOR_RENDER_PRACTICE_SOURCES})
# qtutor_version: the answer key and the practice log name the program that wrote them.
# Threads: the sheet job renders formats side by side.
target_link_libraries(qtutor_render PUBLIC qtutor_catalog qtutor_core nlohmann_json::nlohmann_json fmt::fmt PRIVATE qtutor_templates qtutor_katex KainjowMustache::KainjowMustache Threads::Threads qtutor_version qtutor_warnings)
