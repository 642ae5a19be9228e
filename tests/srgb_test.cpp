#include "brougham/image/srgb.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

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
