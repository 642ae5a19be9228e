#pragma once
// The table behind every 8-bit sRGB encode (brougham/image/srgb.hpp): srgb.cpp builds it at
// compile time, and the scalar encode below and the SIMD kernel of srgb_encode_kernel.cpp
// both read it, so both give the code the definition gives — round half up of 255 · srgb(x).
//
// thresholds[k − 1] is the smallest float whose code is at least k (k = 1..255), so a value's
// code is the number of thresholds at or below it; thresholds[255] is +inf, a sentinel no value
// below 1 reaches. Floats in [0, 1) are grouped in "buckets" that share their top 16 bits
// (sign, exponent and 7 mantissa bits), and bucket_code holds the code of each bucket's
// smallest float. No bucket holds more than one threshold above its first float (srgb.cpp
// asserts it), so a value's code is its bucket's code plus one compare.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

namespace brougham {

inline constexpr std::uint32_t srgb_bucket_shift = 16;
inline constexpr std::size_t srgb_bucket_count =
    std::bit_cast<std::uint32_t>(1.0f) >> srgb_bucket_shift;

struct SrgbEncodeTable {
    std::array<float, 256> thresholds;
    std::array<std::uint8_t, srgb_bucket_count> bucket_code;
    // The SIMD kernel reads a bucket's code as the low byte of a 32-bit gather at its byte, so
    // the table extends three bytes past the last bucket.
    std::array<std::uint8_t, 3> gather_tail;
};

extern const SrgbEncodeTable srgb_encode_table;

// The code of `linear`: 0 at or below 0 and for NaN, 255 from 1 up.
inline std::uint8_t encode_srgb_with(const SrgbEncodeTable& table, float linear) {
    if (!(linear > 0.0f)) return 0; // also NaN
    if (linear >= 1.0f) return 255;
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(linear);
    const unsigned code = table.bucket_code[bits >> srgb_bucket_shift];
    return std::uint8_t(code + unsigned(table.thresholds[code] <= linear));
}

} // namespace brougham
