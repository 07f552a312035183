# catalog: the chapter's JSON content (content/*.json) as data for the renderers:
# sections and their generator specs, step phrases, mistake feedback. Adds nlohmann-json.
set(QTUTOR_CATALOG_SOURCES
  content_catalog.cpp
  mistake_catalog.cpp
  phrase_catalog.cpp
  phrase_source.cpp
)

add_library(qtutor_catalog STATIC ${QTUTOR_CATALOG_SOURCES})
target_link_libraries(qtutor_catalog PUBLIC qtutor_core nlohmann_json::nlohmann_json PRIVATE qtutor_content qtutor_warnings)
