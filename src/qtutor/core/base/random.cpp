#include "qtutor/core/base/random.hpp"

#include <limits>
#include <stdexcept>

namespace qtutor {

std::uint64_t splitmix64_mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

std::uint64_t SplitMix64::next() {
    m_state += 0x9E3779B97F4A7C15ULL; // unsigned: wraps modulo 2^64 by definition
    return splitmix64_mix(m_state);
}

std::int64_t SplitMix64::uniform(std::int64_t low, std::int64_t high) {
    if (low > high) throw std::invalid_argument("SplitMix64::uniform: low > high");
    // Width of the range minus one, computed in unsigned arithmetic (no overflow).
    const std::uint64_t span_minus_one = static_cast<std::uint64_t>(high) - static_cast<std::uint64_t>(low);
    std::uint64_t offset = 0;
    if (span_minus_one == std::numeric_limits<std::uint64_t>::max()) {
        offset = next(); // the whole 64-bit range: every word is one value
    } else {
        const std::uint64_t span = span_minus_one + 1;
        // 2^64 mod span: the words below it form the incomplete block that would
        // make small offsets more likely; they are rejected.
        const std::uint64_t threshold = (0 - span) % span;
        std::uint64_t r = next();
        while (r < threshold) r = next();
        offset = r % span;
    }
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(low) + offset);
}

bool SplitMix64::chance(int percent) {
    if (percent <= 0) return false;
    if (percent >= 100) return true;
    return uniform(0, 99) < percent;
}

std::uint64_t fnv1a_64(std::string_view text) {
    std::uint64_t hash = 0xCBF29CE484222325ULL;
    for (const char c : text) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 0x100000001B3ULL;
    }
    return hash;
}

std::uint64_t derive_seed(std::uint64_t sheet_seed, std::string_view student_id) {
    return splitmix64_mix(sheet_seed ^ splitmix64_mix(fnv1a_64(student_id)));
}

} // namespace qtutor
