#include "brougham/image/srgb.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <glm/vec4.hpp>
#include <gtest/gtest.h>

#include "brougham/raster/simd_target.hpp"

using namespace brougham;

namespace {
// The definition, independent of the table: round half up of 255 · srgb(x) in double.
int expected_code(float x) {
    const double clamped = std::isnan(x) ? 0.0 : std::fmin(std::fmax(double(x), 0.0), 1.0);
    return int(std::floor(255.0 * srgb_from_linear_exact(clamped) + 0.5));
}
} // namespace

TEST(SrgbEncode, KnownValues) {
    EXPECT_EQ(encode_srgb(0.0f), 0);
    EXPECT_EQ(encode_srgb(1.0f), 255);
    EXPECT_EQ(encode_srgb(0.5f), 188); // the classic check: 0.5 linear is 188, not 128
    EXPECT_EQ(encode_srgb(0.0031308f * 0.5f), expected_code(0.0031308f * 0.5f));
}

TEST(SrgbEncode, ClampsAndZeroesNaN) {
    EXPECT_EQ(encode_srgb(-0.5f), 0);
    EXPECT_EQ(encode_srgb(-std::numeric_limits<float>::infinity()), 0);
    EXPECT_EQ(encode_srgb(7.0f), 255);
    EXPECT_EQ(encode_srgb(std::numeric_limits<float>::infinity()), 255);
    EXPECT_EQ(encode_srgb(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(encode_srgb(std::numeric_limits<float>::denorm_min()), 0);
}

TEST(SrgbDecode, RoundTripsAll256Codes) {
    for (int code = 0; code < 256; ++code) {
        const float linear = decode_srgb(std::uint8_t(code));
        EXPECT_EQ(encode_srgb(linear), code) << "code " << code;
        if (code > 0) {
            EXPECT_LT(decode_srgb(std::uint8_t(code - 1)), linear);
        }
    }
    EXPECT_EQ(decode_srgb(0), 0.0f);
    EXPECT_EQ(decode_srgb(255), 1.0f);
}

// The table reproduces the definition exactly: on both sides of every decision threshold
// (where a table could be off by one) and on a dense stride through all floats in [0, 1].
TEST(SrgbEncode, TableEqualsRoundedDefinitionEverywhere) {
    for (int code = 1; code < 256; ++code) {
        const double boundary = linear_from_srgb_exact((code - 0.5) / 255.0);
        const std::uint32_t centre = std::bit_cast<std::uint32_t>(float(boundary));
        for (std::uint32_t bits = centre - 64; bits <= centre + 64; ++bits) {
            const float x = std::bit_cast<float>(bits);
            ASSERT_EQ(encode_srgb(x), expected_code(x)) << "x = " << x << " near code " << code;
        }
    }
    const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
    for (std::uint32_t bits = 0; bits <= one; bits += 4099) {
        const float x = std::bit_cast<float>(bits);
        ASSERT_EQ(encode_srgb(x), expected_code(x)) << "x = " << x;
    }
    // Both sides of every 2^16-float step, where the encoder's bucket table changes entry.
    for (std::uint32_t bits = 1u << 16; bits < one; bits += 1u << 16)
        for (const std::uint32_t b : {bits - 1, bits, bits + 1}) {
            const float x = std::bit_cast<float>(b);
            ASSERT_EQ(encode_srgb(x), expected_code(x)) << "x = " << x << " at a bucket edge";
        }
}

TEST(SrgbEncodePixels, ExposureScalesBeforeEncodeAndNaNsAreCounted) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<glm::vec3> pixels{{0.25f, 0.5f, 2.0f}, {nan, 0.125f, nan}};
    std::vector<std::uint8_t> out(6);
    EXPECT_EQ(encode_pixels(pixels, 1.0f, PixelEncoding::srgb, out), 2u);
    EXPECT_EQ(out[0], 188); // 0.25 · 2 = 0.5
    EXPECT_EQ(out[1], 255); // 1.0
    EXPECT_EQ(out[2], 255); // clamped
    EXPECT_EQ(out[3], 0);   // NaN
    EXPECT_EQ(out[4], encode_srgb(0.25f));
    EXPECT_EQ(out[5], 0);

    EXPECT_EQ(encode_pixels(pixels, -1.0f, PixelEncoding::srgb, out), 2u);
    EXPECT_EQ(out[1], encode_srgb(0.25f));
}

TEST(SrgbEncodePixels, RawEncodingIsTheValueTimes255) {
    const std::vector<glm::vec3> pixels{{0.5f, 1.0f, 0.0f}, {-1.0f, 2.0f, 0.2f}};
    std::vector<std::uint8_t> out(6);
    EXPECT_EQ(encode_pixels(pixels, 0.0f, PixelEncoding::raw, out), 0u);
    const std::vector<std::uint8_t> expected{128, 255, 0, 0, 255, 51};
    EXPECT_EQ(out, expected);
}

// The resolve's row encode is a SIMD kernel dispatched per CPU (src/image/srgb_encode_kernel.cpp):
// at every target this CPU runs, each component's byte is encode_srgb's of value · scale, and
// the NaNs are counted, for rows of every length (whole vectors and tails).
TEST(SrgbEncodeRgba, EverySimdTargetGivesEncodeSrgbsBytes) {
    // Values around every code boundary and every bucket edge, the special values, and a
    // spread of bit patterns of any sign and size.
    std::vector<float> values{0.0f,
                              -0.0f,
                              1.0f,
                              std::nextafter(1.0f, 0.0f),
                              std::numeric_limits<float>::denorm_min(),
                              -std::numeric_limits<float>::denorm_min(),
                              std::numeric_limits<float>::min(),
                              std::numeric_limits<float>::max(),
                              std::numeric_limits<float>::infinity(),
                              -std::numeric_limits<float>::infinity(),
                              std::numeric_limits<float>::quiet_NaN(),
                              -std::numeric_limits<float>::quiet_NaN()};
    for (int code = 1; code < 256; ++code) {
        const std::uint32_t centre =
            std::bit_cast<std::uint32_t>(float(linear_from_srgb_exact((code - 0.5) / 255.0)));
        for (std::uint32_t bits = centre - 3; bits <= centre + 3; ++bits)
            values.push_back(std::bit_cast<float>(bits));
    }
    const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
    for (std::uint32_t bits = 1u << 16; bits < one; bits += 1u << 16)
        for (const std::uint32_t b : {bits - 1, bits, bits + 1})
            values.push_back(std::bit_cast<float>(b));
    std::uint32_t state = 12345;
    for (int i = 0; i < 4000; ++i) {
        state = state * 1664525u + 1013904223u;
        values.push_back(std::bit_cast<float>(state));
        values.push_back(float(state >> 8) / float(1u << 24) * 1.5f - 0.25f);
    }
    while (values.size() % 3 != 0) values.push_back(0.5f);
    // Colours of three of those values each, alpha a NaN the encode must ignore.
    std::vector<glm::vec4> colors;
    for (std::size_t i = 0; i < values.size(); i += 3)
        colors.push_back(
            {values[i], values[i + 1], values[i + 2], std::numeric_limits<float>::quiet_NaN()});

    // A stretch that the table need not read at all: black, negatives, NaN and saturated.
    const float outside[] = {0.0f,
                             -0.0f,
                             -1.0f,
                             std::numeric_limits<float>::quiet_NaN(),
                             1.0f,
                             2.0f,
                             -std::numeric_limits<float>::infinity()};
    for (int i = 0; i < 3 * 40; i += 3)
        colors.push_back({outside[i % 7], outside[(i + 1) % 7], outside[(i + 2) % 7], 0.0f});

    const std::vector<std::string> targets = raster::available_simd_targets();
    for (const std::string& target : targets) {
        raster::use_simd_target(target);
        for (const float scale : {1.0f, 0.5f, 8.0f}) {
            for (std::size_t length = 0; length <= 70 && length <= colors.size(); ++length) {
                const std::span<const glm::vec4> row(colors.data() + 11,
                                                     std::min(length, colors.size() - 11));
                std::vector<std::uint8_t> out(3 * row.size(), 77);
                std::size_t nans = 0;
                for (const glm::vec4& c : row)
                    for (int k = 0; k < 3; ++k) nans += std::isnan(c[k] * scale);
                ASSERT_EQ(encode_srgb_rgba(row, scale, out), nans)
                    << target << ", length " << length;
                for (std::size_t i = 0; i < row.size(); ++i)
                    for (int k = 0; k < 3; ++k)
                        ASSERT_EQ(out[3 * i + std::size_t(k)], encode_srgb(row[i][k] * scale))
                            << target << ": value " << row[i][k] << " × " << scale;
            }
            std::vector<std::uint8_t> out(3 * colors.size());
            encode_srgb_rgba(colors, scale, out);
            for (std::size_t i = 0; i < colors.size(); ++i)
                for (int k = 0; k < 3; ++k)
                    ASSERT_EQ(out[3 * i + std::size_t(k)], encode_srgb(colors[i][k] * scale))
                        << target << ": value " << colors[i][k] << " × " << scale;
        }
    }
    raster::use_simd_target("best");
}
