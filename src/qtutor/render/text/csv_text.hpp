#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

namespace qtutor {

// One CSV field (RFC 4180): as it is, or, when it has a comma, a double quote, a
// line break or spaces at either end, between double quotes with its quotes
// doubled, so that any text reads back unchanged.
std::string csv_field(std::string_view text);

// The fields joined by commas and ended with a newline (LF; RFC 4180 readers accept it).
std::string csv_record(std::initializer_list<std::string_view> fields);

} // namespace qtutor
