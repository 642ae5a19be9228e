// Textures from files: the sRGB decode of every 8-bit code, data textures left linear, an unlit
// textured quad reproducing its texture's 8-bit colours exactly, the alpha-test cut-out, the
// cache loading each file once, and bad files reported with the checker fallback.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "brougham/assets/texture.hpp"
#include "brougham/assets/texture_cache.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/image/image_io.hpp"
#include "brougham/image/srgb.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"
#include "brougham/shading/unlit_shader.hpp"
#include "support/shading_test_support.hpp"

namespace brougham {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("brougham_texture_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// An 8-bit PNG whose texel (x, y) has the codes code(x, y, channel).
template <class Code>
fs::path write_png(const fs::path& file, int w, int h, int channels, Code code) {
    FloatImage image;
    image.width = w;
    image.height = h;
    image.channels = std::vector<std::string>{"R", "G", "B", "A"};
    image.channels.resize(std::size_t(channels));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c)
                image.values.push_back(float(code(x, y, c)) / 255.0f);
    write_float_image(image, file);
    return file;
}

TEST(TextureFiles, ColourTexturesDecodeEvery8BitCodeFromSrgbAndDataStaysLinear) {
    const fs::path file = write_png(temp_dir("codes") / "codes.png", 256, 1, 3,
                                    [](int x, int, int c) { return c == 1 ? 255 - x : x; });
    const Texture colour = load_texture(file, ColorSpace::srgb);
    const Texture data = load_texture(file, ColorSpace::linear);
    for (int code = 0; code < 256; ++code) {
        EXPECT_EQ(colour.level(0).at(code, 0).r, decode_srgb(std::uint8_t(code))) << code;
        EXPECT_EQ(colour.level(0).at(code, 0).g, decode_srgb(std::uint8_t(255 - code))) << code;
        EXPECT_EQ(colour.level(0).at(code, 0).a, 1.0f);
        EXPECT_EQ(data.level(0).at(code, 0).r, float(code) / 255.0f) << code;
        // And back: the encode of the decode is the code.
        EXPECT_EQ(encode_srgb(colour.level(0).at(code, 0).r), code);
    }
    EXPECT_EQ(encode_srgb(0.5f), 188);
}

// A 16×16 texture drawn 1:1 (each pixel centre on a texel centre, level 0).
template <class Rasterizer>
Framebuffer draw_one_to_one(const Texture& texture) {
    Framebuffer fb(16, 16, 1);
    fb.clear({1, 0, 0, 1});
    raster::DrawStats stats;
    UnlitShader shader{shading_test::ortho_clip_from_world(1.0f), {1, 1, 1}, {}};
    shader.maps.color_texture = &texture;
    shader.maps.wrap = WrapMode::clamp;
    Rasterizer{}.draw(shading_test::uv_quad(), shader, {}, fb, stats);
    return fb;
}

int code_of(int x, int y, int c) {
    return (x * 16 + y * 7 + c * 85) % 256;
}

TEST(TextureFiles, UnlitTexturedQuadReproducesTheTexturesBytes) {
    const fs::path file = write_png(temp_dir("unlit") / "t.png", 16, 16, 3, code_of);
    const Texture texture = load_texture(file, ColorSpace::srgb);
    const Framebuffer reference = draw_one_to_one<raster::ReferenceRasterizer>(texture);
    const Framebuffer tiled = draw_one_to_one<raster::TiledRasterizer>(texture);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            for (int c = 0; c < 3; ++c) {
                EXPECT_EQ(encode_srgb(reference.colors()[reference.pixel_index(x, y)][c]),
                          code_of(x, y, c))
                    << x << ", " << y << " channel " << c;
                EXPECT_EQ(tiled.colors()[tiled.pixel_index(x, y)][c],
                          reference.colors()[reference.pixel_index(x, y)][c]);
            }
}

TEST(TextureFiles, AlphaCutOutLeavesExactlyTheTransparentTexelsPixelsUntouched) {
    auto transparent = [](int x, int y) { return (x * x + y * 3) % 5 == 0; };
    const fs::path file =
        write_png(temp_dir("cutout") / "cut.png", 16, 16, 4, [&](int x, int y, int c) {
            if (c == 3) return transparent(x, y) ? 0 : 255;
            return 200;
        });
    const Texture texture = load_texture(file, ColorSpace::srgb);
    for (const Framebuffer& fb : {draw_one_to_one<raster::ReferenceRasterizer>(texture),
                                  draw_one_to_one<raster::TiledRasterizer>(texture)}) {
        int cut = 0;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                const std::size_t p = fb.pixel_index(x, y);
                if (transparent(x, y)) {
                    ++cut;
                    EXPECT_EQ(fb.colors()[p], glm::vec4(1, 0, 0, 1)) << x << ", " << y;
                    EXPECT_EQ(fb.object_ids()[p], 0u);
                    EXPECT_EQ(fb.depths()[p], 1.0f);
                } else {
                    EXPECT_EQ(encode_srgb(fb.colors()[p].g), 200) << x << ", " << y;
                    EXPECT_NE(fb.object_ids()[p], 0u);
                }
            }
        EXPECT_GT(cut, 30);
    }
}

TEST(TextureFiles, CacheLoadsEachFileOnceWhateverThePathSpelling) {
    const fs::path dir = temp_dir("cache");
    fs::create_directories(dir / "sub");
    const fs::path file = write_png(dir / "t.png", 4, 4, 3, code_of);
    TextureCache cache;
    Diagnostics diagnostics;
    const auto a = cache.load(file, ColorSpace::srgb, diagnostics);
    const auto b = cache.load(dir / "sub" / ".." / "t.png", ColorSpace::srgb, diagnostics);
    EXPECT_EQ(a, b);
    EXPECT_EQ(cache.files_read(), 1);
    // The same file as data is another texture (not decoded).
    const auto c = cache.load(file, ColorSpace::linear, diagnostics);
    EXPECT_NE(a, c);
    EXPECT_EQ(cache.files_read(), 2);
    EXPECT_TRUE(diagnostics.warnings().empty());
}

TEST(TextureFiles, MissingCorruptAndUnsupportedFilesWarnByNameAndGiveTheChecker) {
    const fs::path dir = temp_dir("bad");
    std::ofstream(dir / "corrupt.png", std::ios::binary) << "\x89PNG\r\n\x1a\nnot really";
    std::ofstream(dir / "notes.txt") << "hello";
    for (const fs::path& bad : {dir / "missing.png", dir / "corrupt.png", dir / "notes.txt"}) {
        EXPECT_THROW(load_texture(bad, ColorSpace::srgb), Error) << bad;
        TextureCache cache;
        Diagnostics diagnostics;
        const auto texture = cache.load(bad, ColorSpace::srgb, diagnostics);
        EXPECT_EQ(texture, cache.fallback());
        ASSERT_EQ(diagnostics.warnings().size(), 1u) << bad;
        EXPECT_NE(diagnostics.warnings()[0].find(bad.string()), std::string::npos)
            << diagnostics.warnings()[0];
        EXPECT_NE(diagnostics.warnings()[0].find("checker"), std::string::npos);
        // Reported once however often it is asked for.
        cache.load(bad, ColorSpace::srgb, diagnostics);
        EXPECT_EQ(diagnostics.warnings().size(), 1u);
        // --strict: an error naming the file.
        TextureCache strict_cache;
        Diagnostics strict(true);
        try {
            strict_cache.load(bad, ColorSpace::srgb, strict);
            ADD_FAILURE() << "no error for " << bad;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
        }
    }
    // The checker is magenta and black.
    const Texture checker = Texture::missing_checker();
    EXPECT_EQ(checker.level(0).at(0, 0), glm::vec4(1, 0, 1, 1));
    EXPECT_EQ(checker.level(0).at(8, 0), glm::vec4(0, 0, 0, 1));
}

} // namespace
} // namespace brougham
