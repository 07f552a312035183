#include "qtutor/cli/input_text.hpp"

#include <charconv>
#include <cstdint>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "qtutor/core/base/errors.hpp"
#include "qtutor/core/base/utf8.hpp"

namespace qtutor::cli {

void add_encoding_option(CLI::App& command, Encoding& encoding, const std::string& files) {
    command
        .add_option("--encoding", encoding,
                    fmt::format("Encoding of {}: utf8 (checked) or latin1 (ISO 8859-1, converted)", files))
        ->transform(CLI::CheckedTransformer(std::map<std::string, Encoding>{{"utf8", Encoding::Utf8},
                                                                            {"latin1", Encoding::Latin1}}))
        ->default_str("utf8");
}

CLI::Validator seed_range() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            std::uint64_t value = 0;
            const char* end = text.data() + text.size();
            const auto [stop, error] = std::from_chars(text.data(), end, value);
            if (text.empty() || stop != end || error == std::errc::invalid_argument) {
                return fmt::format("'{}' is not a whole number from 0 to {}", text,
                                   std::numeric_limits<std::uint64_t>::max());
            }
            if (error == std::errc::result_out_of_range) {
                return fmt::format("{} is out of range (0 to {})", text, std::numeric_limits<std::uint64_t>::max());
            }
            return "";
        },
        "0..2^64-1");
}

void field_to_utf8(std::string& text, Encoding encoding, const std::string& file, unsigned line,
                   std::string_view column) {
    if (encoding == Encoding::Latin1) {
        std::string out;
        out.reserve(text.size());
        for (const char c : text) {
            const auto b = static_cast<unsigned char>(c);
            if (b < 0x80) {
                out += c;
            } else {
                out += static_cast<char>(0xC0 | (b >> 6));
                out += static_cast<char>(0x80 | (b & 0x3F));
            }
        }
        text = std::move(out);
        return;
    }
    for (std::size_t at = 0; at < text.size();) {
        const Utf8Char c = decode_utf8(text, at);
        if (!c.valid) {
            throw Error(fmt::format("{}:{}: the {} is not valid UTF-8 (byte {} is 0x{:02X}); a Latin-1 file needs "
                                    "--encoding latin1",
                                    file, line, column, at + 1, static_cast<unsigned char>(text[at])));
        }
        at += c.size;
    }
}

void check_length(std::string_view text, std::size_t max, const std::string& what) {
    if (text.size() > max) throw Error(fmt::format("{} is longer than {} bytes", what, max));
}

void check_utf8(std::string_view text, const std::string& what) {
    if (!is_valid_utf8(text)) throw Error(fmt::format("{} is not valid UTF-8: write it in UTF-8", what));
}

} // namespace qtutor::cli
