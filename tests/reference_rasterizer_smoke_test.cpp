#include "brougham/raster/reference_rasterizer.hpp"

#include <gtest/gtest.h>

#include "brougham/shading/unlit_shader.hpp"

using namespace brougham;

TEST(ReferenceRasterizerSmoke, FullScreenQuadCoversEveryPixelOnce) {
    Mesh mesh;
    mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    Framebuffer fb(13, 7, 1);
    raster::DrawStats stats;
    raster::ReferenceRasterizer{}.draw(mesh, UnlitShader{}, {}, fb, stats);
    for (std::uint32_t c : fb.overdraw()) EXPECT_EQ(c, 1u);
    EXPECT_EQ(stats.fragments, 13u * 7u);
}
