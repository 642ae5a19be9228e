// Interpolation (docs/design.md §3): depth is z/w, linear in screen space; varyings are
// perspective-correct ((a/w plane) / (1/w plane)); their screen-space derivatives come
// analytically from the same planes (Fragment::gradient).
//
// The scene: a floor (y = −1 in camera space) seen at a grazing angle, its far edge on the
// sample row just below the horizon, 0.5° above the floor. Its four corners are placed so
// that they project exactly onto the 1/256 grid, so snapping moves nothing and the analytic
// answer (a ray through the sample centre hitting the floor, in double) is the exact one.

#include <cmath>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "support/raster_test_support.hpp"

using namespace brougham;
using namespace brougham::raster_test;

namespace {

constexpr int size = 64; // square viewport, half-size 32
constexpr float near_plane = 0.5f, far_plane = 200.0f;

// Fragment colour = (u, v, 0, 1).
struct UvShader {
    struct Varyings {
        glm::vec2 uv;
    };
    glm::mat4 clip_from_object{1.0f};
    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f), {in.uv}};
    }
    glm::vec4 fragment(const raster::Fragment<Varyings>& f) const {
        return {f.varyings.uv.x, f.varyings.uv.y, 0.0f, 1.0f};
    }
};

// Fragment colour = (∂u/∂x, ∂u/∂y, ∂v/∂x, ∂v/∂y), per pixel, from Fragment::gradient.
struct UvGradientShader {
    using Varyings = UvShader::Varyings;
    glm::mat4 clip_from_object{1.0f};
    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f), {in.uv}};
    }
    glm::vec4 fragment(const raster::Fragment<Varyings>& f) const {
        const glm::vec2 du = f.gradient(0), dv = f.gradient(1);
        return {du.x, du.y, dv.x, dv.y};
    }
};

struct GrazingFloor {
    glm::mat4 clip_from_camera = glm::perspective(glm::radians(60.0f), 1.0f, near_plane, far_plane);
    Mesh mesh;
    double left = 0, right = 0, near_depth = 0, far_depth = 0; // the float corners, in double

    GrazingFloor() {
        const double tx = 1.0 / double(clip_from_camera[0][0]);
        const double ty = 1.0 / double(clip_from_camera[1][1]);
        // The near edge on window row 80 (y_ndc = −1.5, below the viewport), the far edge on
        // row 32.5 (y_ndc = −1/64: the first sample row under the horizon, at 0.5°). The far
        // edge is 1 px wide (x_ndc = ±1/64), so the near edge is 96 px wide (x_ndc = ±1.5).
        const double d_near = 1.0 / (1.5 * ty), d_far = 64.0 / ty;
        const double half_width = (1.0 / 64) * tx * d_far;
        const float l = float(-half_width), r = float(half_width);
        const float zn = float(-d_near), zf = float(-d_far);
        mesh.positions = {{l, -1, zn}, {r, -1, zn}, {r, -1, zf}, {l, -1, zf}};
        mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        mesh.indices = {0, 1, 2, 0, 2, 3};
        left = l, right = r, near_depth = -double(zn), far_depth = -double(zf);
    }

    // Where the ray through window point (px, py) meets the floor, in camera space.
    glm::dvec3 hit(double px, double py) const {
        const glm::dvec3 dir{(px - 32) / 32 / double(clip_from_camera[0][0]),
                             (32 - py) / 32 / double(clip_from_camera[1][1]), -1};
        return (-1.0 / dir.y) * dir;
    }
    glm::dvec2 uv(double px, double py) const {
        const glm::dvec3 p = hit(px, py);
        return {(p.x - left) / (right - left), (-p.z - near_depth) / (far_depth - near_depth)};
    }
    // Window z of the floor point seen at (px, py): (z_clip / w_clip) / 2 + 1/2.
    double window_depth(double px, double py) const {
        const double z = hit(px, py).z;
        const double z_clip = double(clip_from_camera[2][2]) * z + double(clip_from_camera[3][2]);
        return 0.5 * (z_clip / -z) + 0.5;
    }
};

template <class S>
S shader_for(const GrazingFloor& floor) {
    S s;
    s.clip_from_object = floor.clip_from_camera;
    return s;
}

std::string format(double a, double b) {
    std::ostringstream s;
    s.precision(9);
    s << "expected " << a << ", got " << b << " (difference " << b - a << ")";
    return s.str();
}

} // namespace

template <class Rasterizer>
class RasterInterpolation : public ::testing::Test {};
TYPED_TEST_SUITE(RasterInterpolation, RasterizerTypes);

// Every covered sample: u and v within 1e-4 of the analytic perspective-correct value.
TYPED_TEST(RasterInterpolation, UvOnAGrazingPlaneIsPerspectiveCorrect) {
    const GrazingFloor floor;
    const DrawResult r =
        draw_fresh<TypeParam>(size, size, floor.mesh, shader_for<UvShader>(floor), no_culling());
    const Framebuffer& fb = r.framebuffer;
    RasterReport report("perspective-correct uv");
    int covered = 0;
    double worst = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            if (fb.overdraw()[fb.pixel_index(x, y)] == 0) continue;
            ++covered;
            const glm::dvec2 want = floor.uv(x + 0.5, y + 0.5);
            const glm::vec4 got = fb.colors()[fb.sample_index(x, y, 0)];
            for (int c = 0; c < 2; ++c) {
                const double error = std::abs(double(got[c]) - want[c]);
                worst = std::max(worst, error);
                if (!(error <= 1e-4))
                    report.wrong_data(x, y, (c == 0 ? "u " : "v ") + format(want[c], got[c]));
            }
        }
    EXPECT_TRUE(report.result());
    EXPECT_GT(covered, 500);
    // The far edge, on the sample row 32 from x = 31.5 to 32.5, is a top edge: its left end
    // (31.5, 32.5), also on the left side edge, is drawn, its right end is not.
    EXPECT_EQ(fb.overdraw()[fb.pixel_index(31, 32)], 1u);
    EXPECT_EQ(fb.overdraw()[fb.pixel_index(32, 32)], 0u);
    this->RecordProperty("worst_uv_error", std::to_string(worst));
}

// Window z matches the analytic z/w to 1e-6 relative at every covered sample.
TYPED_TEST(RasterInterpolation, DepthIsTheAnalyticZOverW) {
    const GrazingFloor floor;
    const DrawResult r =
        draw_fresh<TypeParam>(size, size, floor.mesh, shader_for<UvShader>(floor), no_culling());
    const Framebuffer& fb = r.framebuffer;
    RasterReport report("window depth z/w");
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            if (fb.overdraw()[fb.pixel_index(x, y)] == 0) continue;
            const double want = floor.window_depth(x + 0.5, y + 0.5);
            const double got = fb.depths()[fb.sample_index(x, y, 0)];
            if (!(std::abs(got - want) <= 1e-6 * want)) report.wrong_data(x, y, format(want, got));
        }
    EXPECT_TRUE(report.result());
}

// Fragment::gradient against central finite differences of the analytic uv (step 1/1024 px,
// in double: truncation error ~h²·|u'''|/6 and rounding ~1e-16/h, both below 1e-9 here).
// Tolerance 1e-4 relative plus 1e-7 absolute. The rasterizer's gradient is (∂P − u·∂Q)/Q in
// float, from float plane coefficients: each term carries ~1e-7 relative error, and the two
// nearly cancel where Q = 1/w is small (near the horizon), which can cost a few more bits; the
// reference rasterizer measures within 1e-5 relative, so 1e-4 leaves room for other correct
// evaluation orders without letting a wrong formula (e.g. a missing u·∂Q term) through.
TYPED_TEST(RasterInterpolation, AnalyticDerivativesMatchFiniteDifferences) {
    const GrazingFloor floor;
    const DrawResult r = draw_fresh<TypeParam>(size, size, floor.mesh,
                                               shader_for<UvGradientShader>(floor), no_culling());
    const Framebuffer& fb = r.framebuffer;
    constexpr double h = 1.0 / 1024;
    RasterReport report("uv derivatives");
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            if (fb.overdraw()[fb.pixel_index(x, y)] == 0) continue;
            const double px = x + 0.5, py = y + 0.5;
            const glm::dvec2 ddx = (floor.uv(px + h, py) - floor.uv(px - h, py)) / (2 * h);
            const glm::dvec2 ddy = (floor.uv(px, py + h) - floor.uv(px, py - h)) / (2 * h);
            const std::array<double, 4> want{ddx.x, ddy.x, ddx.y, ddy.y};
            const glm::vec4 got = fb.colors()[fb.sample_index(x, y, 0)];
            static const char* names[] = {"du/dx ", "du/dy ", "dv/dx ", "dv/dy "};
            for (int c = 0; c < 4; ++c)
                if (!(std::abs(double(got[c]) - want[std::size_t(c)]) <=
                      1e-4 * std::abs(want[std::size_t(c)]) + 1e-7))
                    report.wrong_data(x, y, names[c] + format(want[std::size_t(c)], got[c]));
        }
    EXPECT_TRUE(report.result());
}
