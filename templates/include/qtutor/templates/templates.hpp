#pragma once

#include <span>
#include <string_view>

namespace qtutor::templates {

// The text of templates/<name> ("md/worksheet.mustache"), embedded at build
// time. Throws std::logic_error for a name that is not embedded (a bug, not a
// user error).
std::string_view file(std::string_view name);

// The names of every embedded template, as file() takes them, sorted.
std::span<const std::string_view> names();

} // namespace qtutor::templates
