#pragma once

#include <cstdint>
#include <numeric>

#include "qtutor/core/base/errors.hpp"

namespace qtutor {

// 128-bit intermediates for exact comparisons of 64-bit products (a GCC/Clang extension).
__extension__ using Int128 = __int128;

// 64-bit integer arithmetic that throws OverflowError instead of wrapping.

inline std::int64_t checked_add(std::int64_t a, std::int64_t b) {
    std::int64_t r;
    if (__builtin_add_overflow(a, b, &r)) throw OverflowError();
    return r;
}

inline std::int64_t checked_sub(std::int64_t a, std::int64_t b) {
    std::int64_t r;
    if (__builtin_sub_overflow(a, b, &r)) throw OverflowError();
    return r;
}

inline std::int64_t checked_mul(std::int64_t a, std::int64_t b) {
    std::int64_t r;
    if (__builtin_mul_overflow(a, b, &r)) throw OverflowError();
    return r;
}

// Negation overflows only for INT64_MIN, which we refuse everywhere.
inline std::int64_t checked_neg(std::int64_t a) { return checked_sub(0, a); }

inline std::int64_t checked_abs(std::int64_t a) { return a < 0 ? checked_neg(a) : a; }

// gcd of absolute values; gcd(0, 0) = 0.
inline std::int64_t gcd64(std::int64_t a, std::int64_t b) {
    return std::gcd(checked_abs(a), checked_abs(b));
}

} // namespace qtutor
