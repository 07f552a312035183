#pragma once

#include <cstdint>
#include <string_view>

namespace qtutor {

// The SplitMix64 generator (Steele, Lea and Flood 2014; Vigna's public-domain
// reference code), written out so that every standard library and machine draws
// the same numbers from the same seed: std distributions differ between
// libraries (DESIGN.md, "Randomness and reproducibility").
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : m_state(seed) {}

    // The next 64 random bits: state += 0x9E3779B97F4A7C15, then the finalizer.
    std::uint64_t next();

    // A uniform integer in [low, high], unbiased: draws that fall in the
    // incomplete last block of 2^64 are rejected. Throws std::invalid_argument
    // when low > high.
    std::int64_t uniform(std::int64_t low, std::int64_t high);

    // True with probability percent/100; 0 is never and 100 always true, and
    // only percentages strictly between them consume a draw.
    bool chance(int percent);

    // The current state: the seed plus 0x9E3779B97F4A7C15 per draw so far (mod 2^64).
    std::uint64_t state() const { return m_state; }

private:
    std::uint64_t m_state;
};

// SplitMix64's output function: two xor-shift-multiply rounds and a final
// xor-shift. A bijection of 64-bit words that spreads every input bit.
std::uint64_t splitmix64_mix(std::uint64_t z);

// The 64-bit FNV-1a hash of the bytes of text (offset basis
// 0xCBF29CE484222325, prime 0x100000001B3).
std::uint64_t fnv1a_64(std::string_view text);

// The seed of one student's sheet: splitmix64_mix(sheet_seed ^ splitmix64_mix(fnv1a_64(student_id))).
// Fixed forever: changing it would change every sheet already handed out.
// For one sheet seed, different ids give different seeds unless their FNV-1a hashes collide.
std::uint64_t derive_seed(std::uint64_t sheet_seed, std::string_view student_id);

} // namespace qtutor
