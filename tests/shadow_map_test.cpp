// Shadow mapping against exact expectations: a floor with a box above it under a directional
// light. The map is drawn with the same rasterizer as the frame; pixels under the box's shadow
// get only the ambient term, the lit floor and the box's top are bit for bit the unshadowed
// render (no acne), the 3×3 filter gives k/9 at the shadow's edge, and both rasterizers at any
// thread count give the same bits.

#include "brougham/shading/shadow_map.hpp"

#include <cmath>
#include <cstring>
#include <memory>
#include <set>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "brougham/assets/mesh_bounds.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/shading/depth_shader.hpp"
#include "support/shading_test_support.hpp"

namespace brougham {
namespace {

// The quad [-1, 1]² in the y = 0 plane, facing +y.
Mesh floor_quad() {
    Mesh mesh;
    mesh.positions = {{-1, 0, -1}, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}};
    mesh.normals.assign(4, {0, 1, 0});
    mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

// The cube [-1, 1]³ with flat normals, each face counter-clockwise seen from outside.
Mesh cube() {
    Mesh mesh;
    const glm::vec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const glm::vec3& axis : axes)
        for (const float sign : {1.0f, -1.0f}) {
            const glm::vec3 n = sign * axis;
            const glm::vec3 u = glm::vec3(axis.z, axis.x, axis.y); // ⟂ n
            const glm::vec3 v = glm::cross(n, u);                  // u × v = n
            const std::uint32_t base = std::uint32_t(mesh.positions.size());
            for (const glm::vec2 c :
                 {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                mesh.positions.push_back(n + c.x * u + c.y * v);
                mesh.normals.push_back(n);
            }
            mesh.indices.insert(mesh.indices.end(),
                                {base, base + 1, base + 2, base, base + 2, base + 3});
        }
    return mesh;
}

constexpr int image_side = 128; // the camera sees the floor [-1, 1]², one pixel = 1/64
constexpr float albedo = 0.8f, ambient = 0.1f;
constexpr float box_half = 0.25f, box_bottom = 0.5f, box_top = 1.0f;

// The floor and the box [-0.25, 0.25] × [0.5, 1] × [-0.25, 0.25] above it (turned by
// `box_turn` radians about y), seen from straight above by an orthographic camera (image top
// = −z), under one directional light travelling along `direction` and an ambient light.
struct FloorAndBox {
    Scene scene;
    SceneAssets assets;

    FloorAndBox(glm::vec3 direction, bool shadows, float box_turn = 0) {
        scene.image.width = scene.image.height = image_side;
        scene.camera = Camera::look_at({0, 5, 0}, {0, 0, 0}, {0, 0, -1});
        scene.camera.projection = Projection::orthographic;
        scene.camera.ortho_height = 2;
        Light sun;
        sun.direction = glm::normalize(direction);
        sun.shadows = shadows;
        sun.shadow_map_size = 512;
        Light sky;
        sky.type = LightType::ambient;
        sky.intensity = ambient;
        scene.lights = {sun, sky};
        SceneObject ground, box;
        box.transform.position = {0, 0.5f * (box_bottom + box_top), 0};
        box.transform.orientation = Quaternion::from_axis_angle({0, 1, 0}, box_turn);
        box.transform.scale = glm::vec3(box_half);
        scene.objects = {ground, box};
        ResolvedMaterial grey;
        grey.diffuse = glm::vec3(albedo);
        for (const Mesh& mesh : {floor_quad(), cube()})
            assets.objects.push_back(
                {std::make_shared<const Mesh>(mesh), glm::mat4(1.0f), {{}, grey}});
    }

    Framebuffer render(RenderSettings settings = {}) const {
        Framebuffer fb = make_framebuffer(scene);
        raster::DrawStats stats;
        render_scene(scene, assets, settings, fb, stats);
        return fb;
    }
};

// World (x, z) of pixel (i, j)'s centre.
glm::vec2 floor_point(int i, int j) {
    const glm::vec2 p = shading_test::pixel_to_world(i, j, image_side, 1.0f);
    return {p.x, -p.y};
}

bool same_bits(const glm::vec4& a, const glm::vec4& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// The light travels down and along +x (1 across per 2 down): the box's shadow on the floor is
// x in [−0.25 + 0.5·0.5, 0.25 + 1·0.5] = [0, 0.75], z in [−0.25, 0.25]; the camera sees its
// part beyond the box, x in (0.25, 0.75].
TEST(ShadowMapScene, ShadowIsAmbientOnlyAndTheLitFloorIsExactlyUnshadowed) {
    const glm::vec3 direction{1, -2, 0};
    const Framebuffer shadowed = FloorAndBox(direction, true).render();
    const Framebuffer unshadowed = FloorAndBox(direction, false).render();
    const float m = 3.0f / 64; // 3 pixels: beyond the filter (1.5 texels) and the bias
    const glm::vec4 ambient_only(glm::vec3(albedo) * glm::vec3(ambient), 1.0f);
    const float n_dot_l = 2 / std::sqrt(5.0f);
    int in_shadow = 0, lit_floor = 0, box = 0;
    for (int j = 0; j < image_side; ++j)
        for (int i = 0; i < image_side; ++i) {
            const glm::vec2 p = floor_point(i, j);
            const std::size_t k = shadowed.pixel_index(i, j);
            const glm::vec4 got = shadowed.colors()[k], free = unshadowed.colors()[k];
            const bool on_box = std::abs(p.x) < box_half && std::abs(p.y) < box_half;
            const bool near_edge = std::abs(std::abs(p.x) - box_half) < m ||
                                   std::abs(p.x - 0.75f) < m ||
                                   std::abs(std::abs(p.y) - box_half) < m;
            if (near_edge) continue;
            if (on_box) { // the top faces the light and must not shadow itself
                ++box;
                ASSERT_EQ(shadowed.object_ids()[k], 2u) << i << ", " << j;
                ASSERT_TRUE(same_bits(got, free)) << "box top " << i << ", " << j;
            } else if (p.x > box_half && p.x < 0.75f && std::abs(p.y) < box_half) {
                ++in_shadow;
                ASSERT_TRUE(same_bits(got, ambient_only)) << "shadow " << i << ", " << j;
            } else {
                ++lit_floor;
                ASSERT_TRUE(same_bits(got, free)) << "acne at " << i << ", " << j;
                ASSERT_NEAR(got.r, albedo * (ambient + n_dot_l), 1e-6f);
            }
        }
    EXPECT_GT(in_shadow, 400);
    EXPECT_GT(box, 600);
    EXPECT_GT(lit_floor, 11000);
}

// The shadow map on its own: drawn like the frame's shadow pass, looked up directly.
template <class Rasterizer>
ShadowMap draw_map(Rasterizer&& rasterizer, const FloorAndBox& s) {
    std::vector<glm::vec3> corners;
    for (std::size_t i = 0; i < s.scene.objects.size(); ++i) {
        const MeshBounds b = mesh_bounds(*s.assets.objects[i].mesh);
        const glm::mat4 world_from_object = s.scene.objects[i].transform.world_from_object();
        for (int c = 0; c < 8; ++c)
            corners.push_back(glm::vec3(
                world_from_object * glm::vec4(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y,
                                              c & 4 ? b.max.z : b.min.z, 1.0f)));
    }
    const Light& sun = s.scene.lights[0];
    const std::optional<ShadowCamera> camera =
        fit_shadow_camera(sun.direction, corners, sun.shadow_map_size);
    EXPECT_TRUE(camera.has_value());
    Framebuffer depth(camera->size, camera->size, 1);
    raster::DrawStats stats;
    for (std::size_t i = 0; i < s.scene.objects.size(); ++i)
        rasterizer.draw(
            *s.assets.objects[i].mesh,
            DepthShader{camera->clip_from_world * s.scene.objects[i].transform.world_from_object()},
            {}, depth, stats);
    return ShadowMap(*camera, std::move(depth.depths()));
}

// Straight down: the floor under the box's footprint is dark, the floor around it and the
// box's top are lit, and so is anything outside the map.
TEST(ShadowMap, StraightDownLightShadowsTheFootprint) {
    const FloorAndBox s({0, -1, 0}, true);
    const ShadowMap map = draw_map(raster::ReferenceRasterizer{}, s);
    EXPECT_NEAR(map.camera().texel_size, 2.0f / 508, 1e-6f); // 2 units + 2 texels each side
    const float m = 0.02f;                                   // > 1.5 texels
    for (float x = -0.95f; x <= 0.95f; x += 0.01f)
        for (float z = -0.95f; z <= 0.95f; z += 0.01f) {
            const float edge = std::max(std::abs(x), std::abs(z));
            if (std::abs(edge - box_half) < m) continue;
            const float expected = edge < box_half ? 0.0f : 1.0f;
            ASSERT_EQ(map.visibility({x, 0, z}, 1.0f), expected) << x << ", " << z;
            if (edge < box_half) {
                ASSERT_EQ(map.visibility({x, box_top, z}, 1.0f), 1.0f);
            }
        }
    EXPECT_EQ(map.visibility({3, 0, 0}, 1.0f), 1.0f);  // beside the map
    EXPECT_EQ(map.visibility({0, -5, 0}, 1.0f), 1.0f); // beyond its far plane
    EXPECT_EQ(map.visibility({2, 0, 2}, 0.0f), 0.0f);  // facing away: its own shadow
}

// Across the shadow's edge the visibility is k/9, and (walking out of the shadow) never falls.
// A box turned by 30° makes edges that cross texels at every offset, so many k occur.
TEST(ShadowMap, PercentageCloserFilterGivesNinthsAtTheEdge) {
    const FloorAndBox s({0, -1, 0}, true, 30.0f * 3.14159265f / 180.0f);
    const ShadowMap map = draw_map(raster::TiledRasterizer(2), s);
    std::set<int> ninths;
    for (float z = -0.2f; z <= 0.2f; z += 0.0013f) {
        float previous = 0;
        for (float x = 0.0f; x <= 0.6f; x += 0.0007f) {
            const float v = map.visibility({x, 0, z}, 1.0f);
            const int k = int(std::lround(v * 9));
            ASSERT_EQ(v, float(k) / 9.0f) << x << ", " << z;
            ASSERT_GE(v, previous) << x << ", " << z;
            previous = v;
            ninths.insert(k);
        }
        ASSERT_EQ(previous, 1.0f);
    }
    for (int k = 0; k <= 9; ++k) EXPECT_TRUE(ninths.count(k)) << k << "/9 never occurs";
}

// The frame with shadows: reference and tiled at 1, 2 and 3 threads give the same bits, for a
// straight, a slanted and a grazing light (and 4× MSAA).
TEST(ShadowMapScene, BothRasterizersAndEveryThreadCountGiveTheSameBits) {
    for (const glm::vec3 direction :
         {glm::vec3(0, -1, 0), glm::vec3(0.6f, -1, 0.3f), glm::vec3(-1, -0.15f, 0.4f)})
        for (const int samples : {1, 4}) {
            FloorAndBox s(direction, true, 0.4f);
            s.scene.image.samples = samples;
            RenderSettings settings;
            settings.rasterizer = RasterizerKind::reference;
            const Framebuffer expected = s.render(settings);
            settings.rasterizer = RasterizerKind::tiled;
            for (const int threads : {1, 2, 3}) {
                settings.threads = threads;
                const Framebuffer got = s.render(settings);
                ASSERT_EQ(0, std::memcmp(expected.colors().data(), got.colors().data(),
                                         expected.colors().size() * sizeof(glm::vec4)))
                    << direction.x << " " << samples << "x, " << threads << " threads";
            }
        }
}

// A scene with nothing that could cast (all geometry edge-on to the light) is simply lit.
TEST(ShadowMap, FitNeedsAnArea) {
    const glm::vec3 line[] = {{0, 0, 0}, {0, 1, 0}};
    EXPECT_FALSE(fit_shadow_camera({0, -1, 0}, line, 256).has_value());
    EXPECT_FALSE(fit_shadow_camera({0, -1, 0}, {}, 256).has_value());
    const glm::vec3 flat[] = {{-1, 0, -1}, {1, 0, 1}};
    const std::optional<ShadowCamera> camera = fit_shadow_camera({0, -1, 0}, flat, 256);
    ASSERT_TRUE(camera.has_value());
    EXPECT_GT(camera->depth_range, 0.0f); // a flat floor still gets a depth range
}

} // namespace
} // namespace brougham
