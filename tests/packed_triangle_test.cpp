// What the tiled rasterizer's arena holds of a set-up triangle (raster/detail/packed_triangle.hpp):
// unpacking gives back the set-up triangle, field for field and bit for bit, whatever
// components the shader reads; and a packed triangle holds only the planes read.

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "brougham/raster/detail/packed_triangle.hpp"
#include "brougham/raster/triangle_setup.hpp"
#include "brougham/shading/lambert_shader.hpp"

namespace brougham::raster::detail {
namespace {

constexpr int N = 11;

bool same_bits(const Plane& a, const Plane& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same(const SetupTriangle<N>& a, const SetupTriangle<N>& b) {
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(a.vertices[i].x, b.vertices[i].x);
        EXPECT_EQ(a.vertices[i].y, b.vertices[i].y);
        EXPECT_EQ(a.edges[i].dx, b.edges[i].dx);
        EXPECT_EQ(a.edges[i].dy, b.edges[i].dy);
        EXPECT_EQ(a.edges[i].ax, b.edges[i].ax);
        EXPECT_EQ(a.edges[i].ay, b.edges[i].ay);
        EXPECT_EQ(a.edges[i].bias, b.edges[i].bias);
    }
    EXPECT_EQ(a.min_x, b.min_x);
    EXPECT_EQ(a.min_y, b.min_y);
    EXPECT_EQ(a.max_x, b.max_x);
    EXPECT_EQ(a.max_y, b.max_y);
    EXPECT_EQ(a.front_facing, b.front_facing);
    EXPECT_TRUE(same_bits(a.depth, b.depth));
    EXPECT_TRUE(same_bits(a.inv_w, b.inv_w));
    for (int k = 0; k < N; ++k) EXPECT_TRUE(same_bits(a.varyings[k], b.varyings[k])) << k;
}

TEST(PackedTriangle, UnpackGivesBackTheSetUpTriangleBitForBit) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> coordinate(-1.3f, 1.3f), w(0.2f, 4.0f), value(-5, 5);
    const Viewport viewport{1920, 1080};
    int checked = 0;
    for (int i = 0; i < 4000; ++i) {
        ClipVertex<N> v[3];
        for (ClipVertex<N>& c : v) {
            const float cw = w(rng);
            c.position = {coordinate(rng) * cw, coordinate(rng) * cw, coordinate(rng) * cw, cw};
            for (float& x : c.varyings) x = value(rng);
        }
        const VaryingMask read = VaryingMask(rng()) & ((1u << N) - 1);
        SetupTriangle<N> setup{};
        if (setup_triangle(v[0], v[1], v[2], viewport, FaceCull::none, false, read, setup) !=
            SetupOutcome::visible)
            continue;
        const PackedLayout layout = PackedLayout::of(read, N);
        std::vector<std::byte> packed(layout.bytes);
        pack(setup, layout, packed.data());
        SetupTriangle<N> unpacked{};
        unpack(packed.data(), layout, unpacked);
        expect_same(setup, unpacked);
        ++checked;
    }
    EXPECT_GT(checked, 1000);
}

TEST(PackedTriangle, HoldsOnlyThePlanesTheShaderReads) {
    // Lambert without a texture and point lights reads the normal and the vertex colour: 6 of
    // its 11 components.
    const VaryingMask lambert = brougham::LambertShader{}.varyings_read();
    static_assert(varying_count<brougham::LambertShader::Varyings> == N);
    EXPECT_EQ(PackedLayout::of(lambert, N).read_count, 6);
    EXPECT_EQ(PackedLayout::of(lambert, N).bytes, 132u);
    EXPECT_EQ(PackedLayout::of(0, N).bytes, sizeof(PackedHead));
    EXPECT_EQ(PackedLayout::of((1u << N) - 1, N).bytes, sizeof(PackedHead) + N * sizeof(Plane));
    EXPECT_EQ(sizeof(SetupTriangle<N>), 344u);
}

TEST(PackedTriangle, BoxFillIsTheTrianglesShareOfItsBox) {
    // The right triangle (0, 0), (8, 0), (0, 8) in pixels, in the pixel box [0, 7]²: half.
    PackedHead head{};
    const std::int32_t s = std::int32_t(subpixel_scale);
    head.x[0] = 0, head.y[0] = 0, head.x[1] = 8 * s, head.y[1] = 0, head.x[2] = 0,
    head.y[2] = 8 * s;
    head.min_x = 0, head.min_y = 0, head.max_x = 7, head.max_y = 7;
    EXPECT_FLOAT_EQ(box_fill(head), 0.5f);
    // A sub-pixel sliver in a one-pixel box fills a sliver of it; nothing fills more than all.
    head.x[1] = s / 4, head.y[2] = s / 4, head.max_x = 0, head.max_y = 0;
    EXPECT_FLOAT_EQ(box_fill(head), 1.0f / 32.0f);
    head.x[1] = 40 * s, head.y[2] = 40 * s;
    EXPECT_EQ(box_fill(head), 1.0f);
}

} // namespace
} // namespace brougham::raster::detail
