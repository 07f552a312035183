# render: printers of the expression tree and document renderers. Adds fmt and nlohmann-json.
set(QTUTOR_RENDER_SOURCES
  phrase_catalog.cpp
)

add_library(qtutor_render STATIC ${QTUTOR_RENDER_SOURCES})
target_link_libraries(qtutor_render PUBLIC qtutor_core nlohmann_json::nlohmann_json fmt::fmt PRIVATE qtutor_content qtutor_warnings)
