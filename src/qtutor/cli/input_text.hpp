#pragma once

// Text that comes in through the command line and input files, checked at the
// door by the same rules for every command: seeds, encodings, lengths.

#include <cstddef>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

namespace qtutor::cli {

// The encoding of a roster or answers file: UTF-8 (checked), or Latin-1 (ISO 8859-1,
// each byte the code point U+0000-U+00FF), converted to UTF-8 as it is read.
enum class Encoding { Utf8, Latin1 };

// Adds --encoding utf8|latin1 to a subcommand.
void add_encoding_option(CLI::App& command, Encoding& encoding, const std::string& files);

// Adds --seed, refusing anything but a whole number from 0 to 2^64 - 1 (CLI11
// alone would saturate 2^64 and more to 2^64 - 1 and wrap -1).
template <typename Seed>
CLI::Option* add_seed_option(CLI::App& command, Seed& seed, const std::string& description);
CLI::Validator seed_range();

template <typename Seed>
CLI::Option* add_seed_option(CLI::App& command, Seed& seed, const std::string& description) {
    return command.add_option("--seed", seed, description)->check(seed_range());
}

// A field of an input file as UTF-8: Latin-1 converted, UTF-8 checked. Throws
// qtutor::Error "FILE:LINE: the COLUMN is not valid UTF-8 ..." for bytes that are not.
void field_to_utf8(std::string& text, Encoding encoding, const std::string& file, unsigned line,
                   std::string_view column);

// Throws qtutor::Error "WHAT is longer than MAX bytes" when text is.
void check_length(std::string_view text, std::size_t max, const std::string& what);

// Throws qtutor::Error "WHAT is not valid UTF-8" when text is not (an option typed
// in a Latin-1 terminal); rosters and answers files have --encoding instead.
void check_utf8(std::string_view text, const std::string& what);

} // namespace qtutor::cli
