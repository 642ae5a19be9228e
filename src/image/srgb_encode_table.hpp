#pragma once
// The table behind every 8-bit sRGB encode (brougham/image/srgb.hpp): srgb.cpp builds it at
// compile time, and the scalar encode below and the SIMD kernel of srgb_encode_kernel.cpp
// both read it, so both give the code the definition gives — round half up of 255 · srgb(x).
//
// Floats in (0, 1) are grouped in "buckets" that share their top 16 bits (sign, exponent and 7
// mantissa bits); within a bucket, floats are ordered like their low 16 bits. Codes only grow
// with the float, and no bucket holds more than one float above its first at which the code
// steps up (srgb.cpp asserts it). So one 32-bit entry per bucket says it all: the code of its
// first float (bits 17 and up), and the low 16 bits at which the code steps up by one (bits 0
// to 16; 2^16, which no low half reaches, when it does not step inside the bucket). An encode
// is one read and an integer compare — one gather per lane in the kernel.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

namespace brougham {

inline constexpr std::uint32_t srgb_bucket_shift = 16;
inline constexpr std::size_t srgb_bucket_count =
    std::bit_cast<std::uint32_t>(1.0f) >> srgb_bucket_shift;
inline constexpr std::uint32_t srgb_low_mask = (1u << srgb_bucket_shift) - 1;
inline constexpr std::uint32_t srgb_code_shift = srgb_bucket_shift + 1; // above the step's bits
inline constexpr std::uint32_t srgb_step_mask = (1u << srgb_code_shift) - 1;

struct SrgbEncodeTable {
    std::array<std::uint32_t, srgb_bucket_count> buckets; // code << 17 | low bits of the step
};

extern const SrgbEncodeTable srgb_encode_table;

// The code of `linear`: 0 at or below 0 and for NaN, 255 from 1 up.
inline std::uint8_t encode_srgb_with(const SrgbEncodeTable& table, float linear) {
    if (!(linear > 0.0f)) return 0; // also NaN
    if (linear >= 1.0f) return 255;
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(linear);
    const std::uint32_t entry = table.buckets[bits >> srgb_bucket_shift];
    return std::uint8_t((entry >> srgb_code_shift) +
                        std::uint32_t((bits & srgb_low_mask) >= (entry & srgb_step_mask)));
}

} // namespace brougham
