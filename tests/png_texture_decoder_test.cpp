// brougham_core's PNG texture decoder (stb_image) against the OpenImageIO plugin it stands in
// for: the same pixels, value for value, for every texture under scenes/ and for PNGs of every
// colour type and bit depth made here.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "brougham/core/diagnostics.hpp"
#include "image/oiio_plugin.hpp"
#include "image/png_texture_decoder.hpp"

namespace fs = std::filesystem;
using brougham::decode_png_texture;
using brougham::oiio_plugin::TexturePixels;

namespace {

constexpr std::uint64_t unlimited = ~std::uint64_t(0);

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

TexturePixels plugin_pixels(const std::string& bytes, const fs::path& path) {
    return brougham::oiio_plugin::functions().read_texture_pixels(bytes, path, unlimited);
}

void expect_same_pixels(const TexturePixels& stb, const TexturePixels& plugin,
                        const std::string& what) {
    EXPECT_EQ(stb.width, plugin.width) << what;
    EXPECT_EQ(stb.height, plugin.height) << what;
    EXPECT_EQ(stb.channels, plugin.channels) << what;
    EXPECT_EQ(stb.is_8bit, plugin.is_8bit) << what;
    EXPECT_EQ(stb.is_float, plugin.is_float) << what;
    EXPECT_EQ(stb.codes, plugin.codes) << what;
    ASSERT_EQ(stb.values.size(), plugin.values.size()) << what;
    std::size_t differing = 0, first = 0;
    for (std::size_t i = 0; i < stb.values.size(); ++i)
        if (std::memcmp(&stb.values[i], &plugin.values[i], sizeof(float)) != 0 && !differing++)
            first = i;
    EXPECT_EQ(differing, 0u) << what << ": first at " << first;
}

// ---- A small PNG writer: any IHDR, optional PLTE/tRNS/gAMA, zlib stored blocks -------------

std::uint32_t crc32(const std::string& data) {
    std::uint32_t crc = 0xffffffffu;
    for (const unsigned char c : data) {
        crc ^= c;
        for (int k = 0; k < 8; ++k) crc = crc & 1 ? 0xedb88320u ^ (crc >> 1) : crc >> 1;
    }
    return crc ^ 0xffffffffu;
}

std::string be32(std::uint32_t v) {
    return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
    return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data));
}

std::string zlib_stored(const std::string& raw) {
    std::string out = "\x78\x01";
    std::size_t at = 0;
    do {
        const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
        const bool last = at + n == raw.size();
        out += char(last ? 1 : 0);
        out += char(n & 0xff);
        out += char(n >> 8);
        out += char(~n & 0xff);
        out += char((~n >> 8) & 0xff);
        out += raw.substr(at, n);
        at += n;
    } while (at < raw.size());
    std::uint32_t a = 1, b = 0;
    for (const unsigned char c : raw) {
        a = (a + c) % 65521;
        b = (b + a) % 65521;
    }
    return out + be32(b << 16 | a);
}

struct PngSpec {
    int width = 37, height = 23, bit_depth = 8, colour_type = 2;
    std::string plte{}, trns{}, gama{};
};

int samples_per_pixel(int colour_type) {
    return colour_type == 0   ? 1
           : colour_type == 2 ? 3
           : colour_type == 3 ? 1
           : colour_type == 4 ? 2
                              : 4;
}

// Rows of pseudo-random samples (filter 0). Palette indices at 8 bits run past the 4-entry
// palette, as a hostile file's may.
std::string make_png(const PngSpec& spec) {
    const int bits_per_pixel = samples_per_pixel(spec.colour_type) * spec.bit_depth;
    const std::size_t row_bytes = (std::size_t(spec.width) * bits_per_pixel + 7) / 8;
    std::uint32_t state = 12345;
    std::string raw;
    for (int y = 0; y < spec.height; ++y) {
        raw += '\0';
        for (std::size_t i = 0; i < row_bytes; ++i) {
            state = state * 1664525u + 1013904223u;
            unsigned char byte = char(state >> 24);
            if (spec.colour_type == 3) byte &= 0x33; // indices 0..3 at any depth
            raw += char(byte);
        }
    }
    std::string ihdr = be32(spec.width) + be32(spec.height);
    ihdr += char(spec.bit_depth);
    ihdr += char(spec.colour_type);
    ihdr += std::string("\0\0\0", 3);
    std::string png = "\x89PNG\r\n\x1a\n" + chunk("IHDR", ihdr);
    if (!spec.gama.empty()) png += chunk("gAMA", spec.gama);
    if (!spec.plte.empty()) png += chunk("PLTE", spec.plte);
    if (!spec.trns.empty()) png += chunk("tRNS", spec.trns);
    return png + chunk("IDAT", zlib_stored(raw)) + chunk("IEND", "");
}

void expect_same_as_plugin(const PngSpec& spec, const std::string& what) {
    const std::string png = make_png(spec);
    const auto stb = decode_png_texture(png, what + ".png", unlimited);
    ASSERT_TRUE(stb.has_value()) << what;
    expect_same_pixels(*stb, plugin_pixels(png, what + ".png"), what);
}

} // namespace

TEST(PngTextureDecoder, EveryPngUnderScenesDecodesAsThePluginDoes) {
    int seen = 0;
    for (const auto& entry :
         fs::recursive_directory_iterator(fs::path(BROUGHAM_SOURCE_DIR) / "scenes")) {
        const std::string ext = entry.path().extension().string();
        if (ext != ".png" && ext != ".PNG") continue;
        const std::string bytes = read_file(entry.path());
        const auto stb = decode_png_texture(bytes, entry.path(), unlimited);
        ASSERT_TRUE(stb.has_value()) << entry.path();
        expect_same_pixels(*stb, plugin_pixels(bytes, entry.path()), entry.path().string());
        ++seen;
    }
    EXPECT_GE(seen, 4); // the cow, the viking room, the checker and the cut-out
}

TEST(PngTextureDecoder, EveryColourTypeAndBitDepthDecodesAsThePluginDoes) {
    const std::string palette = [] {
        std::string p;
        for (int i = 0; i < 4; ++i) p += std::string{char(60 * i), char(255 - 50 * i), char(7 * i)};
        return p;
    }();
    for (const int depth : {1, 2, 4, 8, 16})
        expect_same_as_plugin({.bit_depth = depth, .colour_type = 0},
                              "gray" + std::to_string(depth));
    for (const int depth : {8, 16}) {
        const std::string d = std::to_string(depth);
        expect_same_as_plugin({.bit_depth = depth, .colour_type = 2}, "rgb" + d);
        expect_same_as_plugin({.bit_depth = depth, .colour_type = 4}, "gray_alpha" + d);
        expect_same_as_plugin({.bit_depth = depth, .colour_type = 6}, "rgba" + d);
    }
    for (const int depth : {1, 2, 4, 8})
        expect_same_as_plugin({.bit_depth = depth, .colour_type = 3, .plte = palette},
                              "palette" + std::to_string(depth));
    expect_same_as_plugin(
        {.colour_type = 3, .plte = palette, .trns = std::string("\xff\x80\x00\x10", 4)},
        "palette_trns");
    expect_same_as_plugin({.colour_type = 2, .trns = std::string("\0\x10\0\x20\0\x30", 6)},
                          "rgb_trns");
    expect_same_as_plugin({.bit_depth = 16, .colour_type = 0, .trns = std::string("\x12\x34", 2)},
                          "gray16_trns");
    // A gAMA chunk without alpha changes nothing in the pixels.
    expect_same_as_plugin({.colour_type = 2, .gama = be32(45455)}, "rgb_gama");
}

TEST(PngTextureDecoder, AlphaWithGammaAndOtherFormatsAreLeftToThePlugin) {
    EXPECT_FALSE(
        decode_png_texture(make_png({.colour_type = 6, .gama = be32(45455)}), "a.png", unlimited));
    EXPECT_FALSE(decode_png_texture("\xff\xd8\xff\xe0 a JPEG", "a.jpg", unlimited));
    EXPECT_FALSE(decode_png_texture("not an image", "a.png", unlimited));
}

TEST(PngTextureDecoder, ADamagedPngSaysWhatHappened) {
    const std::string png = make_png({});
    try {
        decode_png_texture(png.substr(0, png.size() / 2), "cut.png", unlimited);
        FAIL() << "a PNG cut in half decoded";
    } catch (const brougham::Error& e) {
        EXPECT_EQ(
            std::string(e.what()).rfind("cut.png: cannot read texture: the PNG is cut short", 0),
            0u)
            << e.what();
    }
}

TEST(PngTextureDecoder, TheBudgetIsCheckedBeforeDecoding) {
    const std::string png = make_png({});
    try {
        decode_png_texture(png, "t.png", 1000);
        FAIL() << "decoded past the budget";
    } catch (const brougham::Error& e) {
        EXPECT_NE(std::string(e.what()).find("more than the 0 MiB left"), std::string::npos)
            << e.what();
    }
}
