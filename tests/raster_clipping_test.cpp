// Clipping seen through whole draws (docs/design.md §3): homogeneous near/far clipping before the
// divide, and a guard band in x/y. The coverage of each triangle is compared with the analytic
// visible region: the ray through each sample centre meets the triangle's plane, in double,
// at a camera depth d = −z_camera, and the sample is covered when that point is inside the
// triangle and near ≤ d ≤ far.
//
// Samples within `edge_tolerance_px` of the region's boundary (a triangle edge, the near cut
// or the far cut) are skipped: snapping moves edges by up to 1/512 px and the float clip-space
// intersection by a little more, so there the exact answer is not the analytic one. A sample
// is skipped when the analytic coverage changes anywhere on a ring of radius edge_tolerance_px
// around it; the tests check that few samples are skipped.

#include <cmath>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "support/raster_test_support.hpp"

using namespace brougham;
using namespace brougham::raster_test;

namespace {

constexpr int width = 96, height = 64;
constexpr double near_plane = 0.5, far_plane = 20;
constexpr double edge_tolerance_px = 1.0 / 64;

glm::mat4 projection() {
    return glm::perspective(glm::radians(60.0f), float(width) / float(height), float(near_plane),
                            float(far_plane));
}

using CameraTriangle = std::array<glm::dvec3, 3>; // camera space: looking down −z

// Whether the window point (px, py) sees the triangle between near and far.
bool analytic_covers(const CameraTriangle& t, const glm::mat4& clip_from_camera, double px,
                     double py) {
    const double ndc_x = (px - 0.5 * width) / (0.5 * width);
    const double ndc_y = (0.5 * height - py) / (0.5 * height);
    // The ray through the window point: x_ndc = P00·x / d, y_ndc = P11·y / d at depth d.
    const glm::dvec3 dir{ndc_x / double(clip_from_camera[0][0]),
                         ndc_y / double(clip_from_camera[1][1]), -1.0};
    const glm::dvec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
    const double denom = glm::dot(n, dir);
    if (denom == 0) return false;
    const double depth = glm::dot(n, t[0]) / denom; // the hit is depth · dir, at −z = depth
    if (!(depth >= near_plane && depth <= far_plane)) return false;
    const glm::dvec3 hit = depth * dir;
    for (int i = 0; i < 3; ++i) {
        const glm::dvec3 a = t[std::size_t(i)], b = t[std::size_t((i + 1) % 3)];
        if (glm::dot(n, glm::cross(b - a, hit - a)) < 0) return false;
    }
    return true;
}

struct AnalyticRegion {
    CountMap expected{width, height};
    std::vector<bool> skipped = std::vector<bool>(std::size_t(width * height), false);
    int covered = 0, skipped_count = 0;
};

AnalyticRegion analytic_region(const CameraTriangle& t) {
    const glm::mat4 p = projection();
    AnalyticRegion region;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double sx = x + 0.5, sy = y + 0.5;
            const bool inside = analytic_covers(t, p, sx, sy);
            bool ambiguous = false;
            for (int k = 0; k < 16 && !ambiguous; ++k) {
                const double a = 2 * M_PI * k / 16;
                ambiguous = analytic_covers(t, p, sx + edge_tolerance_px * std::cos(a),
                                            sy + edge_tolerance_px * std::sin(a)) != inside;
            }
            if (ambiguous) {
                region.skipped[std::size_t(y * width + x)] = true;
                ++region.skipped_count;
            } else if (inside) {
                region.expected.at(x, y) = 1;
                ++region.covered;
            }
        }
    return region;
}

Mesh camera_mesh(const CameraTriangle& t) {
    return triangle_mesh({{glm::vec3(t[0]), glm::vec3(t[1]), glm::vec3(t[2])}});
}

// The rasterizer's overdraw against the analytic region, skipped samples aside.
::testing::AssertionResult matches_region(const AnalyticRegion& region, const Framebuffer& fb) {
    RasterReport report("coverage against the analytic visible region");
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (region.skipped[std::size_t(y * width + x)]) continue;
            const int want = region.expected.at(x, y);
            const int got = int(fb.overdraw()[fb.pixel_index(x, y)]);
            const std::string detail =
                "expected " + std::to_string(want) + " fragment(s), got " + std::to_string(got);
            if (got < want) report.missing(x, y, detail);
            if (got > want) report.overlapping(x, y, detail);
        }
    report.note("  (" + std::to_string(region.skipped_count) + " samples within " +
                std::to_string(edge_tolerance_px) + " px of the boundary skipped)");
    return report.result();
}

struct ClipCase {
    const char* name;
    CameraTriangle triangle;
    bool clipped = true; // expected to be cut by some plane (100× is still inside the guard band)
};

// Near 0.5, far 20, 60° vertical field of view on 96 × 64: at depth 4 the view is ±3.46 wide
// and ±2.31 high.
std::vector<ClipCase> visible_clip_cases() {
    return {
        {"crossing_near_in_front_of_the_camera",
         {{{-1.5, -1, -4}, {1.5, -1.2, -4}, {0.1, 0.3, -0.2}}}},
        {"one_vertex_behind_the_camera", {{{-1.5, -1, -4}, {1.5, -1, -3}, {0.3, 1, 2}}}},
        {"two_vertices_behind_the_camera", {{{0.2, -0.3, -3}, {-2, 0.5, 1}, {2, 1, 3}}}},
        // The third vertex projects to about (100, 60) in NDC: 100× the viewport's half-width.
        {"reaching_100x_beyond_the_viewport",
         {{{-1, -1, -4}, {1, -0.5, -4}, {346, 138, -4}}},
         false},
        // The third vertex projects ~5·10^6 px away, beyond the 2^20 px guard band: x/y clipping.
        {"beyond_the_guard_band", {{{-1, -1, -4}, {1, -0.5, -4}, {4e5, -2e5, -4}}}},
        {"crossing_far", {{{-2, -1.5, -5}, {2, -1.5, -5}, {0, 3, -40}}}},
        {"crossing_near_and_far", {{{-0.3, -0.2, -0.2}, {1, -0.8, -30}, {-1, 0.5, -30}}}},
    };
}

std::string describe(const CameraTriangle& t) {
    std::ostringstream s;
    for (const glm::dvec3& p : t) s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
    return s.str();
}

} // namespace

template <class Rasterizer>
class RasterClipping : public ::testing::Test {};
TYPED_TEST_SUITE(RasterClipping, RasterizerTypes);

TYPED_TEST(RasterClipping, CoverageEqualsTheAnalyticVisibleRegion) {
    CoverageShader shader;
    shader.clip_from_object = projection();
    for (const ClipCase& c : visible_clip_cases()) {
        for (bool reverse : {false, true}) {
            CameraTriangle t = c.triangle;
            if (reverse) std::swap(t[1], t[2]);
            SCOPED_TRACE(std::string(c.name) + (reverse ? " (reversed) " : " ") + describe(t));
            const AnalyticRegion region = analytic_region(t);
            ASSERT_GT(region.covered, 50) << "the case should cover a good part of the view";
            EXPECT_LT(region.skipped_count, region.covered / 10 + 8) << "too many skipped";
            const DrawResult r =
                draw_fresh<TypeParam>(width, height, camera_mesh(t), shader, no_culling());
            EXPECT_TRUE(matches_region(region, r.framebuffer));
            EXPECT_EQ(r.stats.clipped, c.clipped ? 1u : 0u);
            EXPECT_EQ(r.stats.rejected + r.stats.degenerate + r.stats.nonfinite, 0u);
        }
    }
}

// A triangle entirely behind the camera (w < 0 at every vertex), entirely between the camera
// and the near plane, or entirely beyond the far plane draws nothing — in particular it is not
// wrapped around through infinity — and is counted as rejected.
TYPED_TEST(RasterClipping, TrianglesOutsideNearOrFarDrawNothing) {
    CoverageShader shader;
    shader.clip_from_object = projection();
    const std::vector<ClipCase> cases{
        {"behind_the_camera", {{{-1, -1, 1}, {1, -1, 1}, {0, 1, 2}}}},
        {"behind_the_camera_and_large", {{{-50, -50, 0.1}, {50, -50, 0.1}, {0, 50, 3}}}},
        {"between_camera_and_near", {{{-0.1, -0.1, -0.3}, {0.1, -0.1, -0.3}, {0, 0.1, -0.4}}}},
        {"beyond_far", {{{-2, -1, -25}, {2, -1, -30}, {0, 2, -40}}}},
    };
    for (const ClipCase& c : cases) {
        SCOPED_TRACE(c.name);
        const DrawResult r =
            draw_fresh<TypeParam>(width, height, camera_mesh(c.triangle), shader, no_culling());
        EXPECT_TRUE(overdraw_matches(CountMap(width, height), r.framebuffer));
        EXPECT_EQ(r.stats.rejected, 1u);
        EXPECT_EQ(r.stats.fragments, 0u);
    }
}
