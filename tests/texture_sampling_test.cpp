// Texture sampling against exact answers: texel centres (nearest), halfway blends (bilinear),
// the mip chain's box filter, the level of detail from known derivatives and from a plane at a
// known angle drawn by both rasterizers, and the wrap modes outside [0, 1].

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "brougham/assets/texture.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"
#include "support/shading_test_support.hpp"

namespace brougham {
namespace {

// A w×h texture whose texel (x, y) is (x, y, x + 10 y, 1): every texel distinct and exact.
Texture ramp(int w, int h) {
    std::vector<glm::vec4> texels;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) texels.emplace_back(float(x), float(y), float(x + 10 * y), 1);
    return Texture(w, h, texels);
}

// uv of texel (x, y)'s centre in a w×h level (v up, row 0 at the top).
glm::vec2 centre(int x, int y, int w, int h) {
    return {(float(x) + 0.5f) / float(w), 1.0f - (float(y) + 0.5f) / float(h)};
}

TEST(TextureSampling, NearestReturnsTheExactTexelAtEveryTexelCentre) {
    const Texture t = ramp(4, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 4; ++x) {
            EXPECT_EQ(t.sample_nearest(centre(x, y, 4, 8), WrapMode::repeat),
                      glm::vec4(float(x), float(y), float(x + 10 * y), 1));
            // Bilinear at a texel centre is that texel too.
            EXPECT_EQ(t.sample_bilinear(centre(x, y, 4, 8), WrapMode::clamp),
                      glm::vec4(float(x), float(y), float(x + 10 * y), 1));
        }
}

TEST(TextureSampling, BilinearHalfwayBetweenTexelCentresIsTheirMean) {
    const Texture t = ramp(4, 4);
    // Between texels (1, 2) and (2, 2): u = 2/4, v of row 2's centre.
    EXPECT_EQ(t.sample_bilinear({0.5f, 1.0f - 2.5f / 4}, WrapMode::clamp),
              glm::vec4(1.5f, 2.0f, 21.5f, 1));
    // The middle of four texel centres (1..2, 1..2).
    EXPECT_EQ(t.sample_bilinear({0.5f, 0.5f}, WrapMode::clamp), glm::vec4(1.5f, 1.5f, 16.5f, 1));
}

TEST(TextureSampling, CheckerGivesExactColoursAtCentresAndTheBlendHalfway) {
    const glm::vec4 white{1, 1, 1, 1}, black{0, 0, 0, 1};
    const Texture t(2, 2, {white, black, black, white});
    EXPECT_EQ(t.sample_nearest(centre(0, 0, 2, 2), WrapMode::repeat), white);
    EXPECT_EQ(t.sample_nearest(centre(1, 0, 2, 2), WrapMode::repeat), black);
    EXPECT_EQ(t.sample_bilinear({0.5f, 0.75f}, WrapMode::clamp), glm::vec4(0.5f, 0.5f, 0.5f, 1));
}

TEST(TextureSampling, MipChainHalvesDownToOneTexelAveraging2x2) {
    const Texture t = ramp(8, 4);
    ASSERT_EQ(t.level_count(), 4); // 8×4, 4×2, 2×1, 1×1
    EXPECT_EQ(t.level(1).width, 4);
    EXPECT_EQ(t.level(1).height, 2);
    EXPECT_EQ(t.level(3).width, 1);
    EXPECT_EQ(t.level(3).height, 1);
    // Level 1 texel (1, 0) = mean of level 0 texels (2..3, 0..1).
    EXPECT_EQ(t.level(1).at(1, 0), glm::vec4(2.5f, 0.5f, 7.5f, 1));
    // The last level is the mean of everything.
    EXPECT_EQ(t.level(3).at(0, 0), glm::vec4(3.5f, 1.5f, 18.5f, 1));
}

TEST(TextureSampling, LevelOfDetailIsLog2OfTheLargerFootprint) {
    const Texture t = ramp(64, 32);
    EXPECT_EQ(t.level_of_detail({1.0f / 64, 0}, {0, 1.0f / 32}), 0.0f);  // one texel per pixel
    EXPECT_EQ(t.level_of_detail({4.0f / 64, 0}, {0, 1.0f / 32}), 2.0f);  // 4 texels along x
    EXPECT_EQ(t.level_of_detail({1.0f / 64, 0}, {0, 8.0f / 32}), 3.0f);  // 8 along y
    EXPECT_EQ(t.level_of_detail({0.25f / 64, 0}, {0, 0.5f / 32}), 0.0f); // magnified: 0
    EXPECT_EQ(t.level_of_detail({1000.0f, 0}, {0, 0}), 6.0f);            // clamped to the last
    EXPECT_NEAR(t.level_of_detail({3.0f / 64, 0}, {0, 4.0f / 64}), std::log2(3.0f), 1e-6f);
}

TEST(TextureSampling, TrilinearBlendsTheTwoNearestLevels) {
    const Texture t = ramp(8, 8);
    const glm::vec2 uv{0.3f, 0.6f};
    const glm::vec2 dx{std::sqrt(8.0f) / 8, 0}, dy{0, 0}; // λ = log2(√8) = 1.5
    const glm::vec4 expected = t.sample_bilinear(uv, WrapMode::clamp, 1) * 0.5f +
                               t.sample_bilinear(uv, WrapMode::clamp, 2) * 0.5f;
    const glm::vec4 got = t.sample_trilinear(uv, dx, dy, WrapMode::clamp);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], expected[c], 1e-5f);
}

TEST(TextureSampling, RepeatTilesAndClampHoldsTheEdgeOutsideTheUnitSquare) {
    const Texture t = ramp(4, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const glm::vec2 uv = centre(x, y, 4, 4);
            const glm::vec4 texel = t.sample_nearest(uv, WrapMode::repeat);
            EXPECT_EQ(t.sample_nearest(uv + glm::vec2(3, -2), WrapMode::repeat), texel);
            EXPECT_EQ(t.sample_nearest(uv + glm::vec2(-1, 5), WrapMode::repeat), texel);
            EXPECT_EQ(t.sample_bilinear(uv + glm::vec2(7, 1), WrapMode::repeat),
                      t.sample_bilinear(uv, WrapMode::repeat));
        }
    // Clamp: beyond the left edge gives column 0, beyond the top gives row 0, for any distance.
    EXPECT_EQ(t.sample_nearest({-0.7f, centre(0, 2, 4, 4).y}, WrapMode::clamp),
              t.level(0).at(0, 2));
    EXPECT_EQ(t.sample_nearest({centre(3, 0, 4, 4).x, 9.0f}, WrapMode::clamp), t.level(0).at(3, 0));
    EXPECT_EQ(t.sample_bilinear({-5.0f, -5.0f}, WrapMode::clamp), t.level(0).at(0, 3));
    // Repeat's bilinear filter wraps across the seam: at u = 0 it blends column 3 and column 0.
    const glm::vec4 seam = t.sample_bilinear({0.0f, centre(0, 1, 4, 4).y}, WrapMode::repeat);
    EXPECT_EQ(seam, (t.level(0).at(3, 1) + t.level(0).at(0, 1)) * 0.5f);
}

// Writes the level of detail of a 256² texture as the red channel.
struct LevelOfDetailShader {
    struct Varyings {
        glm::vec2 uv;
    };
    glm::mat4 clip_from_object{1.0f};
    const Texture* texture = nullptr;

    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f), {in.uv}};
    }
    glm::vec4 fragment(const raster::Fragment<Varyings>& f) const {
        const glm::vec2 du = f.gradient(0), dv = f.gradient(1);
        return {texture->level_of_detail({du.x, dv.x}, {du.y, dv.y}), 0, 0, 1};
    }
};

template <class R>
class TextureMipSelection : public ::testing::Test {};
using Rasterizers = ::testing::Types<raster::ReferenceRasterizer, raster::TiledRasterizer>;
TYPED_TEST_SUITE(TextureMipSelection, Rasterizers);

// A 256² texture on the quad [-1, 1]² seen orthographically at 32 pixels per unit: 256 texels
// over 64 pixels is ρ = 4, level 2. Tilted 60° about x, the quad's height shrinks to cos 60° =
// 1/2 on screen: 256 texels over 32 pixels vertically, ρ = 8, level 3.
TYPED_TEST(TextureMipSelection, PlaneAtAKnownAnglePicksTheAnalyticLevel) {
    const Texture texture(256, 256, std::vector<glm::vec4>(256 * 256, glm::vec4(1)));
    const Mesh quad = shading_test::uv_quad();
    for (const float degrees : {0.0f, 60.0f}) {
        const glm::mat4 tilt = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), {1, 0, 0});
        Framebuffer fb(80, 80, 1);
        fb.clear({-1, 0, 0, 1});
        raster::DrawStats stats;
        raster::DrawSettings settings;
        settings.cull = raster::FaceCull::none;
        TypeParam{}.draw(
            quad, LevelOfDetailShader{shading_test::ortho_clip_from_world(1.25f) * tilt, &texture},
            settings, fb, stats);
        const float expected = degrees == 0 ? 2.0f : 3.0f;
        int drawn = 0;
        for (const glm::vec4& c : fb.colors()) {
            if (c.r < 0) continue;
            ++drawn;
            EXPECT_NEAR(c.r, expected, 1e-4f) << degrees << " degrees";
        }
        EXPECT_GT(drawn, degrees == 0 ? 4000 : 2000);
    }
}

} // namespace
} // namespace brougham
