// Culling (docs/design.md §3, §4): counter-clockwise in y-up NDC is the front; a mirroring object
// transform (det(world_from_object) < 0, DrawSettings::mirrored) flips the sense; culling is
// decided on the sign of the snapped integer area, after clipping.

#include <gtest/gtest.h>

#include "brougham/math/transform.hpp"
#include "support/raster_test_support.hpp"

using namespace brougham;
using namespace brougham::raster_test;

namespace {

constexpr int size = 8;

// In object space = NDC (before any mirroring): a counter-clockwise triangle in the lower left
// and a clockwise one in the upper right. Twice their signed areas in y-up NDC: +0.25, −0.25.
const std::array<glm::vec3, 3> front_in_object{
    {{-0.75f, -0.75f, 0}, {-0.25f, -0.75f, 0}, {-0.75f, -0.25f, 0}}};
const std::array<glm::vec3, 3> back_in_object{
    {{0.25f, 0.25f, 0}, {0.25f, 0.75f, 0}, {0.75f, 0.25f, 0}}};

double ndc_area2(const std::array<glm::vec3, 3>& t) {
    return double(t[1].x - t[0].x) * double(t[2].y - t[0].y) -
           double(t[2].x - t[0].x) * double(t[1].y - t[0].y);
}

// Where the triangle lands in window space once `world_from_object` (x/y only) is applied.
WindowTriangle window_of(const std::array<glm::vec3, 3>& t, const glm::mat4& world_from_object) {
    WindowTriangle w;
    for (int i = 0; i < 3; ++i) {
        const glm::vec4 p = world_from_object * glm::vec4(t[std::size_t(i)], 1);
        w[std::size_t(i)] = {(double(p.x) + 1) * size / 2, (1 - double(p.y)) * size / 2};
    }
    return w;
}

struct CullCase {
    const char* name;
    raster::FaceCull cull;
    bool mirror_transform;        // world_from_object scales x by −1 (and DrawSettings says so)
    bool mirrored_flag;           // DrawSettings::mirrored
    bool front_drawn, back_drawn; // of the object-space front and back triangles
};

} // namespace

template <class Rasterizer>
class RasterCulling : public ::testing::Test {};
TYPED_TEST_SUITE(RasterCulling, RasterizerTypes);

TYPED_TEST(RasterCulling, BackFrontAndNoneWithAndWithoutMirroring) {
    ASSERT_GT(ndc_area2(front_in_object), 0); // counter-clockwise, y up
    ASSERT_LT(ndc_area2(back_in_object), 0);
    using raster::FaceCull;
    const std::vector<CullCase> cases{
        {"back", FaceCull::back, false, false, true, false},
        {"front", FaceCull::front, false, false, false, true},
        {"none", FaceCull::none, false, false, true, true},
        // A negative scale reverses the on-screen winding, and the mirrored flag restores which
        // face is the front: the same triangles as without mirroring survive.
        {"back_mirrored", FaceCull::back, true, true, true, false},
        {"front_mirrored", FaceCull::front, true, true, false, true},
        {"none_mirrored", FaceCull::none, true, true, true, true},
        // The flag alone (no mirroring on screen) flips the sense.
        {"back_flag_only", FaceCull::back, false, true, false, true},
        {"front_flag_only", FaceCull::front, false, true, true, false},
        // A mirroring transform without the flag: on screen, the winding decides.
        {"back_transform_only", FaceCull::back, true, false, false, true},
    };
    for (const CullCase& c : cases) {
        SCOPED_TRACE(c.name);
        Transform transform;
        if (c.mirror_transform) transform.scale = {-1, 1, 1};
        ASSERT_EQ(transform.mirrors(), c.mirror_transform);
        const glm::mat4 world_from_object = transform.world_from_object();

        CoverageShader shader;
        shader.clip_from_object = world_from_object; // NDC = world: identity camera
        raster::DrawSettings settings;
        settings.cull = c.cull;
        settings.mirrored = c.mirrored_flag;
        const DrawResult r = draw_fresh<TypeParam>(
            size, size, triangle_mesh({front_in_object, back_in_object}), shader, settings);

        const WindowTriangle front = window_of(front_in_object, world_from_object);
        const WindowTriangle back = window_of(back_in_object, world_from_object);
        CountMap expected(size, size);
        if (c.front_drawn) expected += oracle_overdraw({front}, size, size);
        if (c.back_drawn) expected += oracle_overdraw({back}, size, size);
        EXPECT_TRUE(overdraw_matches(expected, r.framebuffer));
        EXPECT_EQ(r.stats.culled, std::uint64_t(!c.front_drawn) + std::uint64_t(!c.back_drawn));

        // Fragment::front_facing (the shader's red channel) says which face was drawn.
        const CountMap front_only = oracle_overdraw({front}, size, size);
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                if (r.framebuffer.overdraw()[r.framebuffer.pixel_index(x, y)] == 0) continue;
                const bool is_front_triangle = front_only.at(x, y) > 0;
                const bool faces_front =
                    c.mirrored_flag == c.mirror_transform ? is_front_triangle : !is_front_triangle;
                EXPECT_EQ(r.framebuffer.colors()[r.framebuffer.sample_index(x, y, 0)].r,
                          faces_front ? 1.0f : 0.0f)
                    << "front_facing at (" << x << ", " << y << ")";
            }
    }
}

// Culling happens after clipping: a triangle crossing the near plane is culled or drawn by its
// own winding (its clipped pieces keep it), never dropped for being clipped.
TYPED_TEST(RasterCulling, ClippedTrianglesAreCulledByTheirOwnWinding) {
    // Counter-clockwise in y-up NDC, one vertex outside near (z < −w with w = 1).
    const std::array<glm::vec3, 3> front{{{-1, -1, -3}, {1, -1, 0}, {-1, 1, 0}}};
    const std::array<glm::vec3, 3> back{{front[0], front[2], front[1]}};
    raster::DrawSettings settings; // cull back

    const DrawResult drawn =
        draw_fresh<TypeParam>(size, size, triangle_mesh({front}), CoverageShader{}, settings);
    EXPECT_EQ(drawn.stats.clipped, 1u);
    EXPECT_EQ(drawn.stats.culled, 0u);
    EXPECT_GT(drawn.stats.fragments, 8u) << overdraw_picture(drawn.framebuffer);

    const DrawResult culled =
        draw_fresh<TypeParam>(size, size, triangle_mesh({back}), CoverageShader{}, settings);
    EXPECT_EQ(culled.stats.clipped, 1u);
    EXPECT_GE(culled.stats.culled, 1u); // one per piece of the clipped polygon
    EXPECT_EQ(culled.stats.fragments, 0u) << overdraw_picture(culled.framebuffer);
}
