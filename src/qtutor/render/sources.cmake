# The sources of render, in two lists: one home for both builds.
# QTUTOR_RENDER_WEB_SOURCES is what the WebAssembly API (src/qtutor/wasm/web_api.cpp)
# reaches: printers, the solution renderers, the key's item reader and writer, the
# check report. QTUTOR_RENDER_NATIVE_SOURCES is the rest, which only the native
# build has: sheets, pictures, templates, KaTeX, grading and practice (files,
# threads, megabytes of assets). Paths are relative to this folder.
set(QTUTOR_RENDER_WEB_SOURCES
  text/html_text.cpp
  text/latex_text.cpp
  text/markdown_text.cpp
  text/text_width.cpp
  print/answer_display.cpp
  print/expr_printer.cpp
  print/latex_printer.cpp
  print/linear_printer.cpp
  print/number_layout.cpp
  print/print_support.cpp
  solution/html_renderer.cpp
  solution/json_renderer.cpp
  solution/latex_renderer.cpp
  solution/markdown_renderer.cpp
  solution/prompt_renderer.cpp
  solution/text_renderer.cpp
  key/answer_key.cpp
  key/answer_key_json.cpp
  key/answer_key_reader.cpp
  key/key_fields.cpp
  key/key_verification.cpp
  key/policy_text.cpp
  report/check_report.cpp
  sheet/item_section.cpp
)

set(QTUTOR_RENDER_NATIVE_SOURCES
  text/csv_text.cpp
  text/file_name.cpp
  picture/rotation_picture.cpp
  picture/sheet_pictures.cpp
  picture/svg_picture.cpp
  picture/tikz_picture.cpp
  sheet/katex_assets.cpp
  sheet/moodle_xml.cpp
  sheet/sheet_documents.cpp
  sheet/sheet_job.cpp
  sheet/sheet_sink.cpp
  sheet/template_set.cpp
  report/grade_book.cpp
  report/grade_report.cpp
  practice/practice_log.cpp
  practice/practice_text.cpp
)
