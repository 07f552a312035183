# render: printers of the expression tree and document renderers. Adds fmt and kainjow mustache.
include("${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake")
add_library(qtutor_render STATIC ${QTUTOR_RENDER_WEB_SOURCES} ${QTUTOR_RENDER_NATIVE_SOURCES})
# qtutor_version: the answer key and the practice log name the program that wrote them.
# Threads: the sheet job renders formats side by side.
target_link_libraries(qtutor_render PUBLIC qtutor_catalog qtutor_core nlohmann_json::nlohmann_json fmt::fmt PRIVATE qtutor_templates qtutor_katex qtutor_web_module KainjowMustache::KainjowMustache Threads::Threads qtutor_version qtutor_warnings)
