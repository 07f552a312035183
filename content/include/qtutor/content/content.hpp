#pragma once

#include <string_view>

namespace qtutor::content {

// The text of content/<name>, embedded at build time. Throws std::logic_error
// for a name that is not embedded (a bug, not a user error).
std::string_view file(std::string_view name);

} // namespace qtutor::content
