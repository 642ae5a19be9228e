// Lambert against the analytic answer: a finely tessellated unit sphere (and the same sphere
// scaled non-uniformly and turned by a quaternion, an ellipsoid) under an orthographic camera
// and one directional light. Every interior pixel must equal the sRGB-encoded
// albedo · max(0, n·l) · intensity within 2/255, n the analytic normal at that pixel.

#include <cmath>
#include <cstdlib>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "brougham/image/srgb.hpp"
#include "brougham/math/quaternion.hpp"
#include "brougham/math/transform.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"
#include "brougham/shading/lambert_shader.hpp"
#include "support/shading_test_support.hpp"

namespace brougham {
namespace {

using shading_test::ortho_clip_from_world;
using shading_test::pixel_to_world;

constexpr int n = 200;       // image side
constexpr float half = 1.6f; // world half-extent of the view
const glm::vec3 albedo{0.8f, 0.6f, 0.4f};
const glm::vec3 light_colour{1.0f, 0.9f, 0.8f};
constexpr float intensity = 1.5f;

struct Result {
    int checked = 0;
    int worst = 0;
};

// Draws `world_from_object` · sphere and compares each pixel whose surface is more than a
// couple of pixels inside the silhouette (`inside(x, y)` gives the analytic world normal and
// how far inside it is, in world units, or nothing).
template <class Rasterizer, class Analytic>
Result check_lambert(const glm::mat4& world_from_object, Analytic&& analytic) {
    static const Mesh sphere = shading_test::unit_sphere(384, 192);
    const glm::vec3 to_light = glm::normalize(glm::vec3(0.4f, 0.7f, 0.6f));
    LambertShader shader{ortho_clip_from_world(half) * world_from_object,
                         normal_matrix_of(world_from_object),
                         albedo,
                         {{0, 0, 0}, {{to_light, light_colour * intensity}}, {}}};
    Framebuffer fb(n, n, 1);
    fb.clear({0, 0, 0, 1});
    raster::DrawStats stats;
    Rasterizer{}.draw(sphere, shader, {}, fb, stats);

    Result result;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            glm::vec3 normal;
            if (!analytic(pixel_to_world(i, j, n, half), normal)) continue;
            const glm::vec3 expected =
                albedo * std::max(0.0f, glm::dot(normal, to_light)) * intensity * light_colour;
            const glm::vec4 got = fb.colors()[fb.pixel_index(i, j)];
            EXPECT_NE(fb.object_ids()[fb.pixel_index(i, j)], 0u) << i << ", " << j;
            for (int c = 0; c < 3; ++c) {
                const int diff = std::abs(int(encode_srgb(got[c])) - int(encode_srgb(expected[c])));
                result.worst = std::max(result.worst, diff);
                EXPECT_LE(diff, 2) << "pixel " << i << ", " << j << " channel " << c;
            }
            ++result.checked;
        }
    return result;
}

template <class R>
class ShadingLambert : public ::testing::Test {};
using Rasterizers = ::testing::Types<raster::ReferenceRasterizer, raster::TiledRasterizer>;
TYPED_TEST_SUITE(ShadingLambert, Rasterizers);

TYPED_TEST(ShadingLambert, UnitSphereMatchesAnalyticNormalEverywhereInside) {
    const float margin = 3 * 2 * half / n; // three pixels inside the silhouette
    const Result r = check_lambert<TypeParam>(glm::mat4(1.0f), [&](glm::vec2 p, glm::vec3& nrm) {
        const float r2 = p.x * p.x + p.y * p.y;
        if (std::sqrt(r2) > 1.0f - margin) return false;
        nrm = glm::vec3(p.x, p.y, std::sqrt(1.0f - r2)); // the front point, unit length
        return true;
    });
    EXPECT_GT(r.checked, 10000); // most of the disc of radius 1 (≈ 12 000 pixels)
}

TYPED_TEST(ShadingLambert, ScaledRotatedSphereMatchesAnalyticEllipsoidNormal) {
    // world_from_object = R(q) · S: the surface is { w : |S⁻¹ Rᵀ w| = 1 }, whose gradient
    // 2 R S⁻² Rᵀ w is the analytic normal (what the inverse-transpose normal matrix must give).
    const glm::vec3 scale{1.4f, 0.7f, 0.9f};
    const Quaternion q = Quaternion::from_axis_angle({1.0f, 2.0f, 0.5f}, 0.9f);
    const glm::mat3 rotation = q.to_mat3();
    const glm::mat4 world_from_object =
        glm::mat4(rotation) *
        glm::mat4(glm::mat3(glm::vec3(scale.x, 0, 0), glm::vec3(0, scale.y, 0),
                            glm::vec3(0, 0, scale.z)));
    const glm::mat3 a = rotation *
                        glm::mat3(glm::vec3(1 / (scale.x * scale.x), 0, 0),
                                  glm::vec3(0, 1 / (scale.y * scale.y), 0),
                                  glm::vec3(0, 0, 1 / (scale.z * scale.z))) *
                        glm::transpose(rotation); // wᵀ A w = 1 on the surface
    const Result r = check_lambert<TypeParam>(world_from_object, [&](glm::vec2 p, glm::vec3& nrm) {
        // The ray (p.x, p.y, z): A33 z² + 2 (A31 x + A32 y) z + (A11 x² + 2 A12 x y + A22 y²) − 1 =
        // 0.
        const double x = p.x, y = p.y;
        const double qa = a[2][2];
        const double qb = 2 * (a[0][2] * x + a[1][2] * y);
        const double qc = a[0][0] * x * x + 2 * a[1][0] * x * y + a[1][1] * y * y - 1;
        const double disc = qb * qb - 4 * qa * qc;
        // Keep well inside the silhouette: the discriminant grows like the distance to it.
        if (disc < 0.4 * qa) return false;
        const double z = (-qb + std::sqrt(disc)) / (2 * qa); // the front (largest z) point
        nrm = glm::normalize(a * glm::vec3(float(x), float(y), float(z)));
        return true;
    });
    EXPECT_GT(r.checked, 5000);
}

} // namespace
} // namespace brougham
