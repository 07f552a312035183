// item_section (declared in sheet_documents.hpp) in a file of its own: the JSON key's
// items need it, and the WebAssembly build (cmake/wasm.cmake) has them without the sheets.
#include "qtutor/render/sheet/sheet_documents.hpp"

#include "qtutor/catalog/content_catalog.hpp"

namespace qtutor {

std::string item_section(const Exercise& exercise) {
    return exercise.section.empty() ? section_of(exercise.problem.kind).slug : exercise.section;
}

} // namespace qtutor
