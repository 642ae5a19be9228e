// 4× MSAA: coverage and depth per sample at the standard pattern, shading once per pixel at the
// centre, resolve in linear space, EXR Z the nearest sample, and the two rasterizers (and any
// thread count) agreeing bit for bit.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <memory>

#include "brougham/assets/mesh_cache.hpp"
#include "brougham/image/image_io.hpp"
#include "brougham/raster/resolve.hpp"
#include "brougham/scene/scene_parser.hpp"
#include "brougham/views/view.hpp"
#include "support/raster_test_support.hpp"

namespace brougham {
namespace {

using raster_test::RasterizerTypes;
using raster_test::WindowTriangle;

template <class R>
class Msaa : public ::testing::Test {};
TYPED_TEST_SUITE(Msaa, RasterizerTypes);

// A window-space rectangle [x0, x1] × [y0, y1] as two triangles.
std::vector<WindowTriangle> rectangle(double x0, double y0, double x1, double y1) {
    return {{{{x0, y0}, {x1, y0}, {x1, y1}}}, {{{x0, y0}, {x1, y1}, {x0, y1}}}};
}

// A vertical edge at x = 8 + f: of pixel 8's samples (x offsets 0.375, 0.875, 0.125, 0.625)
// exactly those left of f are covered, so the resolved value is their fraction.
TYPED_TEST(Msaa, AnEdgeGetsIntermediateValues) {
    const struct {
        double f;
        float coverage;
    } cases[] = {{0.25, 0.25f}, {0.5, 0.5f}, {0.75, 0.75f}, {0.0625, 0.0f}, {0.9375, 1.0f}};
    for (const auto& c : cases) {
        Framebuffer fb(16, 16, 4);
        fb.clear(glm::vec4(0, 0, 0, 1));
        raster_test::draw_window_triangles<TypeParam>(fb, rectangle(0, 0, 8 + c.f, 16));
        const Image image = resolve_framebuffer(fb, Camera{});
        for (int y = 0; y < 16; ++y) {
            const std::size_t p = fb.pixel_index(8, y);
            ASSERT_EQ(image.coverage[p], c.coverage) << c.f;
            // CoverageShader writes green 1 on geometry; the background is black.
            ASSERT_EQ(image.color[p].g, c.coverage) << c.f;
            ASSERT_EQ(image.coverage[fb.pixel_index(7, y)], 1.0f);
            ASSERT_EQ(image.coverage[fb.pixel_index(9, y)], 0.0f);
        }
    }
}

// One perspective triangle with varying uv: where all four samples are covered, every sample
// holds exactly the 1× pixel's colour (shading happens once, at the centre, which lies inside
// the samples' hull), and the resolved mean is that colour.
TEST(MsaaScene, AFullyCoveredPixelEqualsTheOneSampleResult) {
    Scene scene;
    scene.image.width = 48, scene.image.height = 32;
    scene.camera = Camera::look_at({0.3f, 1.2f, 2.5f}, {0, 0, 0}, {0, 1, 0});
    SceneObject object;
    object.cull = CullMode::none;
    scene.objects.push_back(object);
    Mesh mesh;
    mesh.positions = {{-3, 0, 2}, {3, 0, 2}, {0.2f, 0, -4}};
    mesh.uvs = {{0, 0}, {4, 0.3f}, {1.7f, 3}};
    mesh.indices = {0, 1, 2};
    SceneAssets assets;
    assets.objects.push_back({std::make_shared<const Mesh>(mesh), glm::mat4(1.0f), {}});

    for (const RasterizerKind kind : {RasterizerKind::reference, RasterizerKind::tiled}) {
        RenderSettings settings;
        settings.rasterizer = kind;
        raster::DrawStats stats;
        Framebuffer one = make_framebuffer(scene);
        render_view(View::uv, scene, assets, settings, one, stats);
        scene.image.samples = 4;
        Framebuffer four = make_framebuffer(scene);
        scene.image.samples = 1;
        render_view(View::uv, scene, assets, settings, four, stats);
        const Image one_image = resolve_framebuffer(one, scene.camera);
        const Image four_image = resolve_framebuffer(four, scene.camera);
        int full = 0, partial = 0;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 48; ++x) {
                const std::size_t p = one.pixel_index(x, y);
                if (four_image.coverage[p] < 1.0f) {
                    partial += four_image.coverage[p] > 0;
                    continue;
                }
                ++full;
                for (int s = 0; s < 4; ++s)
                    ASSERT_EQ(0, std::memcmp(&four.colors()[four.sample_index(x, y, s)],
                                             &one.colors()[p], sizeof(glm::vec4)))
                        << x << "," << y << " sample " << s;
                ASSERT_EQ(four_image.color[p], one_image.color[p]) << x << "," << y;
                ASSERT_EQ(four_image.depth[p] <= one_image.depth[p], true);
            }
        EXPECT_GT(full, 300);
        EXPECT_GT(partial, 20); // and the edges are anti-aliased
    }
}

// The showcase scene (textures, several materials, Blinn-Phong) at 4×: both rasterizers and
// two thread counts give the same samples, bit for bit.
TEST(MsaaScene, TiledEqualsReferenceBitForBitAtFourSamples) {
    Diagnostics diagnostics;
    const std::vector<std::string> overrides{"image.samples=4", "image.width=160",
                                             "image.height=90"};
    const Scene scene =
        parse_scene_file(std::filesystem::path(BROUGHAM_SOURCE_DIR) / "scenes" / "showcase.toml",
                         diagnostics, overrides);
    ASSERT_EQ(scene.image.samples, 4);
    MeshCache cache;
    const SceneAssets assets = load_scene_assets(scene, cache, diagnostics);
    const auto draw = [&](RasterizerKind kind, int threads) {
        RenderSettings settings;
        settings.rasterizer = kind;
        settings.threads = threads;
        Framebuffer fb = make_framebuffer(scene);
        raster::DrawStats stats;
        render_scene(scene, assets, settings, fb, stats);
        return fb;
    };
    const Framebuffer ref = draw(RasterizerKind::reference, 1);
    std::size_t drawn = 0;
    for (const float d : ref.depths()) drawn += d < 1.0f;
    EXPECT_GT(drawn, ref.depths().size() / 4);
    for (const int threads : {1, 2}) {
        const Framebuffer tiled = draw(RasterizerKind::tiled, threads);
        ASSERT_EQ(0, std::memcmp(ref.colors().data(), tiled.colors().data(),
                                 ref.colors().size() * sizeof(glm::vec4)))
            << threads << " thread(s)";
        ASSERT_EQ(0, std::memcmp(ref.depths().data(), tiled.depths().data(),
                                 ref.depths().size() * sizeof(float)));
        ASSERT_EQ(ref.object_ids(), tiled.object_ids());
    }
}

// A near rectangle whose edge halves pixel 8's samples over a far one: the EXR's Z is the near
// depth (the nearest sample, not a mean), A counts both surfaces' samples, RGB is the mean.
TEST(MsaaScene, ExrZIsTheNearestSample) {
    Framebuffer fb(16, 8, 4);
    fb.clear(glm::vec4(0, 0, 0, 1));
    raster::DrawStats stats;
    const auto draw = [&](const std::vector<WindowTriangle>& rect, float z_ndc, std::uint32_t id) {
        Mesh mesh = raster_test::window_mesh(rect, 16, 8);
        for (glm::vec3& p : mesh.positions) p.z = z_ndc;
        raster::ReferenceRasterizer{}.draw(mesh, raster_test::CoverageShader{},
                                           raster_test::no_culling(id), fb, stats);
    };
    draw(rectangle(0, 0, 16, 8), 0.5f, 1);   // far: window z 0.75
    draw(rectangle(0, 0, 8.5, 8), -0.5f, 2); // near: window z 0.25
    Camera camera = Camera::look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
    camera.projection = Projection::orthographic;
    camera.near = 1, camera.far = 9; // planar depth = 1 + 8·z_window
    const Image image = resolve_framebuffer(fb, camera);
    const std::filesystem::path exr =
        std::filesystem::path(::testing::TempDir()) / "brougham_msaa_nearest_z.exr";
    write_image(image, exr);
    const FloatImage read = read_image(exr);
    const int z = read.find_channel("Z"), a = read.find_channel("A");
    ASSERT_GE(z, 0);
    ASSERT_GE(a, 0);
    for (int y = 0; y < 8; ++y) {
        EXPECT_FLOAT_EQ(read.at(8, y, std::size_t(z)), 3.0f);  // 1 + 8 · 0.25: the near samples
        EXPECT_FLOAT_EQ(read.at(12, y, std::size_t(z)), 7.0f); // 1 + 8 · 0.75
        EXPECT_EQ(read.at(8, y, std::size_t(a)), 1.0f);        // every sample drawn
    }
    std::filesystem::remove(exr);
}

} // namespace
} // namespace brougham
