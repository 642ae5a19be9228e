// DrawStats (docs/design.md §3): degenerate input — zero area, NaN or infinite positions after
// transformation — is dropped and counted, never a crash or a hang; culled, clipped and
// rejected triangles are counted too.

#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "support/raster_test_support.hpp"

using namespace brougham;
using namespace brougham::raster_test;

namespace {

constexpr int size = 8;
constexpr float not_a_number = std::numeric_limits<float>::quiet_NaN();
constexpr float infinity = std::numeric_limits<float>::infinity();

std::uint64_t total_overdraw(const Framebuffer& fb) {
    std::uint64_t sum = 0;
    for (std::uint32_t c : fb.overdraw()) sum += c;
    return sum;
}

// Identity clip_from_object: positions are NDC with w = 1; counter-clockwise is the front.
using Tri = std::array<glm::vec3, 3>;
const Tri visible{{{-1, -1, 0}, {0, -1, 0}, {-1, 0, 0}}};            // lower-left quarter
const Tri back_facing{{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}};            // clockwise
const Tri crossing_near{{{0, -1, -3}, {1, -1, 0.5f}, {1, 0, 0.5f}}}; // z < −w at one vertex
const Tri beyond_far{{{0, 0, 2}, {1, 0, 3}, {0, 1, 2}}};             // z > w everywhere
const Tri collinear{{{-1, 0.5f, 0}, {0, 0.75f, 0}, {1, 1, 0}}};      // zero area
const Tri snaps_to_a_point{{{0.5f, 0.5f, 0}, {0.5001f, 0.5f, 0}, {0.5f, 0.5001f, 0}}}; // < 1/256 px
const Tri with_nan{{{-1, -1, 0}, {not_a_number, -1, 0}, {-1, 0, 0}}};
const Tri with_infinity{{{-1, -1, 0}, {0, -1, 0}, {-1, infinity, 0}}};

} // namespace

template <class Rasterizer>
class RasterStats : public ::testing::Test {};
TYPED_TEST_SUITE(RasterStats, RasterizerTypes);

TYPED_TEST(RasterStats, EachKindOfDroppedTriangleIsCounted) {
    const Mesh mesh = triangle_mesh({visible, back_facing, crossing_near, beyond_far, collinear,
                                     snaps_to_a_point, with_nan, with_infinity});
    raster::DrawSettings settings; // cull back
    const DrawResult r = draw_fresh<TypeParam>(size, size, mesh, CoverageShader{}, settings);
    const raster::DrawStats& s = r.stats;
    EXPECT_EQ(s.triangles_in, 8u);
    EXPECT_EQ(s.culled, 1u);
    EXPECT_EQ(s.clipped, 1u);
    EXPECT_EQ(s.rejected, 1u);
    EXPECT_EQ(s.degenerate, 2u);
    EXPECT_EQ(s.nonfinite, 2u);
    EXPECT_EQ(s.fragments, total_overdraw(r.framebuffer));

    // Exactly the visible triangle and the part of the near-crossing one inside the volume.
    const DrawResult alone =
        draw_fresh<TypeParam>(size, size, triangle_mesh({visible}), CoverageShader{}, settings);
    // Window (0, 8), (4, 8), (0, 4): the samples strictly below its hypotenuse y = x + 4 (1 + 2 +
    // 3 of them); the 4 samples on it are on a right edge and out.
    EXPECT_EQ(alone.stats.fragments, 6u);
    EXPECT_GT(s.fragments, alone.stats.fragments);
}

// Finite object positions that overflow to infinity under the transform are dropped as
// non-finite; so are NaN matrices. Nothing is drawn and nothing crashes.
TYPED_TEST(RasterStats, PositionsThatBecomeNonFiniteAfterTransformationAreDropped) {
    CoverageShader overflow;
    overflow.clip_from_object = glm::scale(glm::mat4(1), glm::vec3(1e30f));
    Mesh mesh = triangle_mesh({{{{-1e10f, -1e10f, 0}, {1e10f, -1e10f, 0}, {0, 1e10f, 0}}}});
    DrawResult r = draw_fresh<TypeParam>(size, size, mesh, overflow, no_culling());
    EXPECT_EQ(r.stats.nonfinite, 1u);
    EXPECT_EQ(total_overdraw(r.framebuffer), 0u);

    CoverageShader poisoned;
    poisoned.clip_from_object[3][3] = not_a_number; // w is NaN for every vertex
    r = draw_fresh<TypeParam>(size, size, triangle_mesh({visible, back_facing}), poisoned,
                              no_culling());
    EXPECT_EQ(r.stats.nonfinite, 2u);
    EXPECT_EQ(total_overdraw(r.framebuffer), 0u);
}

// A mesh of nothing but garbage still terminates promptly with every triangle accounted for.
TYPED_TEST(RasterStats, ManyDegenerateTrianglesAreAllAccountedFor) {
    std::vector<Tri> garbage;
    for (int i = 0; i < 3000; ++i) {
        const float t = float(i) / 3000;
        switch (i % 3) {
        case 0:
            garbage.push_back({{{t, t, 0}, {t, t, 0}, {t, t, 0}}});
            break; // a point
        case 1:
            garbage.push_back({{{-t, 0, 0}, {0, 0, 0}, {t, 0, 0}}});
            break; // a line
        default:
            garbage.push_back(
                {{{not_a_number, t, 0}, {infinity, -infinity, not_a_number}, {t, t, 0}}});
            break; // NaN/inf
        }
    }
    const DrawResult r =
        draw_fresh<TypeParam>(size, size, triangle_mesh(garbage), CoverageShader{}, no_culling());
    const raster::DrawStats& s = r.stats;
    EXPECT_EQ(s.triangles_in, 3000u);
    EXPECT_EQ(s.degenerate, 2000u);
    EXPECT_EQ(s.nonfinite, 1000u);
    EXPECT_EQ(s.fragments, 0u);
    EXPECT_EQ(total_overdraw(r.framebuffer), 0u);
}
