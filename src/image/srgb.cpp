#include "brougham/image/srgb.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "brougham/math/portable_math.hpp"
#include "image/srgb_encode_table.hpp"

namespace brougham {

namespace {

// The transfer function and its inverse, in double through portable::pow, so the tables
// below come out the same whether the compiler or a CPU evaluates them.
constexpr double srgb_from_linear(double linear) {
    if (linear <= 0.0031308) return 12.92 * linear;
    return 1.055 * portable::pow(linear, 1.0 / 2.4) - 0.055;
}

constexpr double linear_from_srgb(double encoded) {
    if (encoded <= 0.04045) return encoded / 12.92;
    return portable::pow((encoded + 0.055) / 1.055, 2.4);
}

// The definition the table must reproduce: round half up of 255 · srgb(x), x in [0, 1]
// (the operand is at least 0.5, so truncation is the floor).
constexpr int reference_code(float linear) {
    return int(255.0 * srgb_from_linear(double(linear)) + 0.5);
}

// thresholds[k - 1] is the smallest float x in [0, 1] whose code is at least k (k = 1..255),
// so the code of x is the number of thresholds ≤ x. Floats in [0, 1] are ordered like their
// bit patterns, so the search steps through bit patterns: from the float nearest the inverse
// at the code's midpoint, a step or two at most.
using Thresholds = std::array<float, 255>;

constexpr Thresholds build_thresholds() {
    Thresholds thresholds{};
    for (int code = 1; code <= 255; ++code) {
        std::uint32_t bits =
            std::bit_cast<std::uint32_t>(float(linear_from_srgb((code - 0.5) / 255.0)));
        if (reference_code(std::bit_cast<float>(bits)) >= code)
            while (bits > 0 && reference_code(std::bit_cast<float>(bits - 1)) >= code) --bits;
        else
            while (reference_code(std::bit_cast<float>(bits)) < code) ++bits;
        thresholds[std::size_t(code - 1)] = std::bit_cast<float>(bits);
    }
    return thresholds;
}

// The bucket entries of srgb_encode_table.hpp from the thresholds: each bucket's code is the
// number of thresholds at or below its first float, and its step the low bits of the next
// threshold when that lies inside the bucket. The code steps at most once inside a bucket (the
// static_assert below), so that is every step.
constexpr SrgbEncodeTable build_encode_table() {
    SrgbEncodeTable t{};
    const Thresholds thresholds = build_thresholds();
    std::size_t below = 0; // thresholds ≤ the bucket's first float; buckets ascend
    for (std::size_t b = 0; b < srgb_bucket_count; ++b) {
        const float first = std::bit_cast<float>(std::uint32_t(b) << srgb_bucket_shift);
        while (below < thresholds.size() && thresholds[below] <= first) ++below;
        std::uint32_t step = srgb_low_mask + 1; // no step inside the bucket
        if (below < thresholds.size()) {
            const std::uint32_t next = std::bit_cast<std::uint32_t>(thresholds[below]);
            if (next >> srgb_bucket_shift == b) step = next & srgb_low_mask;
        }
        t.buckets[b] = std::uint32_t(below) << srgb_code_shift | step;
    }
    return t;
}

// The most thresholds inside one bucket above its first float: the steps an encode may take
// past its bucket's code.
constexpr int most_steps_in_a_bucket(const Thresholds& thresholds) {
    std::array<int, srgb_bucket_count> steps{};
    for (const float threshold : thresholds) {
        const std::uint32_t bits = std::bit_cast<std::uint32_t>(threshold);
        const std::size_t b = bits >> srgb_bucket_shift;
        if (b < srgb_bucket_count &&
            threshold > std::bit_cast<float>(std::uint32_t(b) << srgb_bucket_shift))
            ++steps[b];
    }
    int most = 0;
    for (const int n : steps) most = n > most ? n : most;
    return most;
}

using DecodeTable = std::array<float, 256>;

constexpr DecodeTable build_decode_table() {
    DecodeTable t{};
    for (int code = 0; code < 256; ++code)
        t[std::size_t(code)] = float(linear_from_srgb(code / 255.0));
    return t;
}

constexpr DecodeTable decode_table = build_decode_table();

} // namespace

// Both tables are baked into the executable by the compiler: no start-up work, and no libm.
extern constexpr SrgbEncodeTable srgb_encode_table = build_encode_table();

// At most one step past a bucket's code, so the encode is one load and a compare, no branch on
// the value beyond the range checks (srgb_encode_table.hpp's encode_srgb_with).
static_assert(most_steps_in_a_bucket(build_thresholds()) <= 1);

double srgb_from_linear_exact(double linear) {
    return srgb_from_linear(linear);
}

double linear_from_srgb_exact(double encoded) {
    return linear_from_srgb(encoded);
}

std::uint8_t encode_srgb(float linear) {
    return encode_srgb_with(srgb_encode_table, linear);
}

float decode_srgb(std::uint8_t code) {
    return decode_table[code];
}

std::uint8_t quantize_unorm8(float value) {
    if (!(value > 0.0f)) return 0;
    if (value >= 1.0f) return 255;
    return std::uint8_t(std::floor(double(value) * 255.0 + 0.5));
}

float exposure_scale(float stops) {
    return portable::exp2(stops);
}

std::size_t encode_pixels(std::span<const glm::vec3> pixels, float exposure_stops,
                          PixelEncoding encoding, std::span<std::uint8_t> out) {
    if (out.size() != pixels.size() * 3)
        throw std::invalid_argument("encode_pixels: output must hold 3 bytes per pixel");
    const SrgbEncodeTable& table = srgb_encode_table;
    const float scale = exposure_scale(exposure_stops);
    std::size_t nan_count = 0;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const float value = pixels[i][c] * scale;
            if (std::isnan(value)) ++nan_count;
            out[3 * i + std::size_t(c)] = encoding == PixelEncoding::srgb
                                              ? encode_srgb_with(table, value)
                                              : quantize_unorm8(value);
        }
    }
    return nan_count;
}

} // namespace brougham
