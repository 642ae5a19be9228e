// Watertightness (docs/design.md §3): triangles sharing edges never both cover a sample and never
// both miss one. Measured with the overdraw counter, culling off.

#include <cmath>
#include <filesystem>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "brougham/math/camera.hpp"
#include "brougham/math/quaternion.hpp"
#include "support/raster_test_support.hpp"
#include "support/tiny_obj_reader.hpp"

using namespace brougham;
using namespace brougham::raster_test;

namespace {

// A parallelogram P0 + s·U + t·V (s, t ∈ [0, 1]) tiled by a jittered grid of cells × cells
// cells, each cut along a random diagonal, each triangle with a random winding. Its edges have
// slopes 1/6 and −6 and pass through many sample centres, so its own boundary exercises the
// fill rule too: the expected overdraw there comes from the oracle.
struct JitteredTiling {
    static constexpr int viewport = 256;
    static constexpr int cells = 71; // 71 × 71 × 2 = 10082 triangles
    static inline const glm::dvec2 origin{38.5, 4.5};
    static inline const glm::dvec2 step_u{3.0, 0.5}, step_v{-0.5, 3.0}; // one cell, ≈ 3.04 px

    std::vector<WindowTriangle> triangles;

    // The outline as two triangles, for the oracle.
    static std::vector<WindowTriangle> outline() {
        const glm::dvec2 u = double(cells) * step_u, v = double(cells) * step_v;
        return {{origin, origin + u, origin + u + v}, {origin, origin + u + v, origin + v}};
    }

    explicit JitteredTiling(std::uint32_t seed) {
        SeededRandom rng(seed);
        // Interior points move by at most 0.6 px per axis (a multiple of 1/256), well under the
        // ≈ 2.1 px from a corner to the cell's opposite diagonal: every cell stays convex, so
        // either diagonal cuts it into two triangles that tile it. Boundary points stay on the
        // outline.
        std::vector<glm::dvec2> points;
        for (int j = 0; j <= cells; ++j)
            for (int i = 0; i <= cells; ++i) {
                glm::dvec2 p = origin + double(i) * step_u + double(j) * step_v;
                if (i > 0 && i < cells && j > 0 && j < cells)
                    p += glm::dvec2(rng.integer(-153, 153), rng.integer(-153, 153)) / 256.0;
                points.push_back(p);
            }
        const auto at = [&](int i, int j) { return points[std::size_t(j * (cells + 1) + i)]; };
        for (int j = 0; j < cells; ++j)
            for (int i = 0; i < cells; ++i) {
                const glm::dvec2 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1),
                                 d = at(i, j + 1);
                std::array<WindowTriangle, 2> pair =
                    rng.coin() ? std::array<WindowTriangle, 2>{{{a, b, c}, {a, c, d}}}
                               : std::array<WindowTriangle, 2>{{{a, b, d}, {b, c, d}}};
                for (WindowTriangle& t : pair) {
                    if (rng.coin()) std::swap(t[1], t[2]);
                    triangles.push_back(t);
                }
            }
    }
};

bool tiling_has_no_overlaps(const JitteredTiling& tiling) {
    // The triangles lie inside the outline and cover it, so they overlap nowhere exactly when
    // their areas add up to the outline's (and none is degenerate).
    double total = 0;
    for (const WindowTriangle& t : tiling.triangles) {
        const double area2 =
            (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y);
        if (area2 == 0) return false;
        total += std::abs(area2);
    }
    const glm::dvec2 u = double(JitteredTiling::cells) * JitteredTiling::step_u,
                     v = double(JitteredTiling::cells) * JitteredTiling::step_v;
    return std::abs(total - 2 * std::abs(u.x * v.y - u.y * v.x)) < 1e-6;
}

} // namespace

template <class Rasterizer>
class RasterWatertight : public ::testing::Test {};
TYPED_TEST_SUITE(RasterWatertight, RasterizerTypes);

// ≥ 10,000 random triangles tiling a parallelogram: overdraw exactly 1 at every pixel whose
// centre is inside it, 0 outside, and on its boundary whatever the oracle says.
TYPED_TEST(RasterWatertight, RandomTilingOfAQuadCoversEachInsideSampleOnce) {
    constexpr int size = JitteredTiling::viewport;
    const CountMap expected = oracle_overdraw(JitteredTiling::outline(), size, size);
    ASSERT_EQ(expected.max(), 1);
    for (std::uint32_t seed : {1u, 2u, 3u}) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const JitteredTiling tiling(seed);
        ASSERT_GE(tiling.triangles.size(), 10000u);
        ASSERT_TRUE(tiling_has_no_overlaps(tiling)) << "the tiling itself overlaps: fix the test";
        const DrawResult r = draw_fresh<TypeParam>(
            size, size, window_mesh(tiling.triangles, size, size), CoverageShader{}, no_culling());
        EXPECT_EQ(r.stats.triangles_in, tiling.triangles.size());
        EXPECT_EQ(r.stats.degenerate + r.stats.culled + r.stats.nonfinite, 0u);
        EXPECT_TRUE(overdraw_matches(expected, r.framebuffer));
    }
}

// 2000 thin spokes around a vertex on the pixel centre (64.5, 64.5): the centre is covered
// once, and every other sample exactly as the oracle says (once inside the rim, 0 outside).
TYPED_TEST(RasterWatertight, ThinFanAroundAPixelCentreCoversEachSampleOnce) {
    constexpr int size = 128, spokes = 2000;
    const glm::dvec2 centre{64.5, 64.5};
    std::vector<glm::dvec2> rim;
    for (int i = 0; i < spokes; ++i) {
        const double angle = 2 * M_PI * i / spokes;
        rim.push_back(
            glm::round((centre + 60.0 * glm::dvec2(std::cos(angle), std::sin(angle))) * 256.0) /
            256.0);
    }
    std::vector<WindowTriangle> fan;
    for (int i = 0; i < spokes; ++i)
        fan.push_back({centre, rim[std::size_t(i)], rim[std::size_t((i + 1) % spokes)]});
    const CountMap expected = oracle_overdraw(fan, size, size);
    ASSERT_EQ(expected.max(), 1);
    ASSERT_EQ(expected.at(64, 64), 1);
    const DrawResult r = draw_fresh<TypeParam>(size, size, window_mesh(fan, size, size),
                                               CoverageShader{}, no_culling());
    EXPECT_TRUE(overdraw_matches(expected, r.framebuffer));
}

namespace {

// A uniformly distributed unit quaternion (Shoemake), from seeded uniforms.
Quaternion random_orientation(SeededRandom& rng) {
    const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    return Quaternion{float(a * std::sin(2 * M_PI * u2)), float(a * std::cos(2 * M_PI * u2)),
                      float(b * std::sin(2 * M_PI * u3)), float(b * std::cos(2 * M_PI * u3))}
        .normalized();
}

} // namespace

// A closed mesh (every edge shared by exactly two triangles, consistently oriented) drawn with
// culling off: front and back layers pair up, so every pixel is covered an even number of
// times. 20 seeded random orientations, seen through a perspective camera.
TYPED_TEST(RasterWatertight, ClosedMeshCoversEveryPixelAnEvenNumberOfTimes) {
    const std::filesystem::path path =
        std::filesystem::path(BROUGHAM_MODELS_DIR) / "common-3d-test-models/data/cow.obj";
    if (!std::filesystem::exists(path))
        GTEST_SKIP() << "closed test mesh not found: " << path << " (BROUGHAM_MODELS_DIR)";
    const Mesh cow = read_tiny_obj(path);

    // Centre the cow and scale it into the unit sphere.
    glm::vec3 lo = cow.positions[0], hi = lo;
    for (const glm::vec3& p : cow.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const glm::vec3 centre = 0.5f * (lo + hi);
    float radius = 0;
    for (const glm::vec3& p : cow.positions) radius = std::max(radius, glm::length(p - centre));

    constexpr int width = 200, height = 150;
    Camera camera = Camera::look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
    camera.fov_y = glm::radians(40.0f);
    const glm::mat4 clip_from_world = camera.clip_from_world(float(width) / float(height));

    constexpr std::uint32_t seed = 42;
    SeededRandom rng(seed);
    for (int pose = 0; pose < 20; ++pose) {
        const Quaternion q = random_orientation(rng);
        SCOPED_TRACE(::testing::Message()
                     << "seed " << seed << ", pose " << pose << ", quaternion (" << q.w << ", "
                     << q.x << ", " << q.y << ", " << q.z << ")");
        const glm::mat4 world_from_object = q.to_mat4() *
                                            glm::scale(glm::mat4(1), glm::vec3(1 / radius)) *
                                            glm::translate(glm::mat4(1), -centre);
        CoverageShader shader;
        shader.clip_from_object = clip_from_world * world_from_object;
        const DrawResult r = draw_fresh<TypeParam>(width, height, cow, shader, no_culling());

        RasterReport report("closed mesh overdraw parity");
        std::size_t drawn = 0;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const std::uint32_t c = r.framebuffer.overdraw()[r.framebuffer.pixel_index(x, y)];
                if (c > 0) ++drawn;
                if (c % 2 != 0)
                    report.wrong_data(x, y,
                                      "odd overdraw " + std::to_string(c) +
                                          ": a crack (MISSING) or a double hit (OVERLAPPING)");
            }
        EXPECT_TRUE(report.result());
        EXPECT_GT(drawn, std::size_t(width * height / 20)) << "the cow is barely on screen";
    }
}
