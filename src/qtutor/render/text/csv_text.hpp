#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

namespace qtutor {

// One CSV field (RFC 4180): as it is, or, when it has a comma, a double quote, a
// line break or spaces at either end, between double quotes with its quotes
// doubled. A field a spreadsheet would run as a formula (starting with = + - @,
// a tab or a carriage return, OWASP's list) gets a ' in front, unless it is a
// plain number (-2, -0.5, +3), which a spreadsheet only shows as a number; so
// does a field that starts with such a ' already ('=x is written ''=x).
// csv_unguarded takes the ' away again, so any text reads back unchanged.
std::string csv_field(std::string_view text);

// A field as csv_field was given it: a ' before a formula's first character removed.
std::string_view csv_unguarded(std::string_view field);

// The fields joined by commas and ended with a newline (LF; RFC 4180 readers accept it).
std::string csv_record(std::initializer_list<std::string_view> fields);

} // namespace qtutor
