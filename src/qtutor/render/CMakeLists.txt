# render: printers of the expression tree and document renderers. Adds fmt, nlohmann-json and kainjow mustache.
set(QTUTOR_RENDER_SOURCES
  phrase_catalog.cpp
  file_name.cpp
  content_catalog.cpp
  expr_printer.cpp
  latex_printer.cpp
  latex_text.cpp
  linear_printer.cpp
  number_layout.cpp
  print_support.cpp
  answer_display.cpp
  json_renderer.cpp
  latex_renderer.cpp
  markdown_renderer.cpp
  html_text.cpp
  html_renderer.cpp
  katex_assets.cpp
  phrase_source.cpp
  text_renderer.cpp
  text_width.cpp
  prompt_renderer.cpp
  template_set.cpp
  sheet_documents.cpp
  rotation_picture.cpp
  svg_picture.cpp
  tikz_picture.cpp
  sheet_pictures.cpp
  answer_key_json.cpp
  moodle_xml.cpp
  answer_key_reader.cpp
  mistake_catalog.cpp
  check_report.cpp
  csv_text.cpp
  grade_book.cpp
  grade_report.cpp
  practice_text.cpp
  practice_log.cpp
)

add_library(qtutor_render STATIC ${QTUTOR_RENDER_SOURCES})
target_link_libraries(qtutor_render PUBLIC qtutor_core nlohmann_json::nlohmann_json fmt::fmt PRIVATE qtutor_content qtutor_templates qtutor_katex KainjowMustache::KainjowMustache qtutor_warnings)
# The answer key names the program that wrote it.
target_compile_definitions(qtutor_render PRIVATE "QTUTOR_VERSION=\"${PROJECT_VERSION}\"")
