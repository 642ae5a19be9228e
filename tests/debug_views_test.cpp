// Debug views with exact or analytic expectations: depth of planes at known distances, the
// normals of an axis-aligned cube, uv and barycentric values at pixel centres, the overdraw-heat
// legend against the counts, wireframe pixels on the projected edges, triangles per tile.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>
#include <set>
#include <string>

#include <glm/geometric.hpp>

#include "support/cli_process.hpp"

#include "brougham/raster/detail/tile_grid.hpp"
#include "brougham/raster/resolve.hpp"
#include "brougham/views/depth_view.hpp"
#include "brougham/views/overdraw_view.hpp"
#include "brougham/views/tiles_view.hpp"
#include "brougham/views/view.hpp"
#include "brougham/views/wireframe_view.hpp"

namespace brougham {
namespace {

using testing_support::TempDir;

// An orthographic camera down −z whose world units are pixels: world (x, y) is window
// (x + W/2, H/2 − y).
Scene pixel_scene(int width, int height) {
    Scene scene;
    scene.image.width = width;
    scene.image.height = height;
    scene.camera = Camera::look_at({0, 0, 10}, {0, 0, 0}, {0, 1, 0});
    scene.camera.projection = Projection::orthographic;
    scene.camera.ortho_height = float(height);
    return scene;
}

void add_object(Scene& scene, SceneAssets& assets, Mesh mesh, CullMode cull = CullMode::none) {
    SceneObject object;
    object.cull = cull;
    scene.objects.push_back(object);
    ObjectAssets loaded;
    loaded.mesh = std::make_shared<const Mesh>(std::move(mesh));
    assets.objects.push_back(std::move(loaded));
}

// Two triangles, counter-clockwise seen from +z, with uv (0,0) at `lo` and (1,1) at `hi`.
Mesh quad(glm::vec3 lo, glm::vec3 hi, bool with_uvs = true) {
    Mesh m;
    m.positions = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
    if (with_uvs) m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

// An axis-aligned cube [−1, 1]³ with one flat normal per face, counter-clockwise from outside.
Mesh flat_cube() {
    Mesh m;
    const glm::vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    const glm::vec3 faces[6][3] = {{x, y, z},  {-x, z, y}, {y, z, x},
                                   {-y, x, z}, {z, x, y},  {-z, y, x}}; // n, u, v with u × v = n
    for (const auto& f : faces) {
        const auto base = std::uint32_t(m.positions.size());
        for (const glm::vec2 c :
             {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
            m.positions.push_back(f[0] + c.x * f[1] + c.y * f[2]);
            m.normals.push_back(f[0]);
        }
        for (const std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
    }
    return m;
}

Image render_and_resolve(View view, const Scene& scene, const SceneAssets& assets,
                         RasterizerKind kind = RasterizerKind::reference) {
    Framebuffer fb = make_framebuffer(scene);
    raster::DrawStats stats;
    RenderSettings settings;
    settings.rasterizer = kind;
    render_view(view, scene, assets, settings, fb, stats);
    return resolve_framebuffer(fb, scene.camera);
}

double point_segment_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 d = b - a;
    const double len2 = glm::dot(d, d);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * d));
}

TEST(DepthView, PlaneFacingThePerspectiveCameraAtFiveUnits) {
    Scene scene = pixel_scene(64, 48);
    scene.camera = Camera::look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
    SceneAssets assets;
    add_object(scene, assets, quad({-100, -100, -5}, {100, 100, -5}));
    const Image image = render_and_resolve(View::depth, scene, assets);
    for (std::size_t p = 0; p < image.pixel_count(); ++p) ASSERT_NEAR(image.depth[p], 5.0, 1e-3);
    // One distance everywhere: the grey view maps it to the nearest grey, 255.
    for (const glm::vec3 g : depth_view(image)) ASSERT_EQ(g, glm::vec3(1.0f));
}

TEST(DepthView, WritesTheSamePngWhateverTheExtensionsCase) {
    Scene scene = pixel_scene(16, 8);
    SceneAssets assets;
    add_object(scene, assets, quad({-4, -2, -1}, {4, 2, 1}));
    Framebuffer fb = make_framebuffer(scene);
    raster::DrawStats stats;
    render_view(View::depth, scene, assets, RenderSettings{}, fb, stats);
    const Image image = resolve_framebuffer(fb, scene.camera);
    TempDir dir;
    const auto bytes = [](const std::filesystem::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    write_view(View::depth, scene, assets, fb, image, dir.path / "d.png");
    write_view(View::depth, scene, assets, fb, image, dir.path / "d.Png");
    EXPECT_EQ(bytes(dir.path / "d.Png"), bytes(dir.path / "d.png")); // the raw grey PNG both
}

TEST(DepthView, TiltedPlaneUnderOrthographicIsLinearInX) {
    Scene scene = pixel_scene(64, 32);
    SceneAssets assets;
    // z = −x/16 at world x ∈ [−40, 40]: planar depth from the camera at z = 10 is 10 + x/16.
    Mesh m = quad({-40, -40, 2.5f}, {40, 40, -2.5f});
    m.positions[1].z = m.positions[2].z = -2.5f;
    m.positions[0].z = m.positions[3].z = 2.5f;
    add_object(scene, assets, m);
    const Image image = render_and_resolve(View::depth, scene, assets);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) {
            const double world_x = x + 0.5 - 32;
            ASSERT_NEAR(image.depth[std::size_t(y * 64 + x)], 10 + world_x / 16, 1e-4)
                << x << "," << y;
        }
}

TEST(NormalsView, AxisAlignedCubeShowsThreeExactFaceColours) {
    Scene scene = pixel_scene(96, 96);
    scene.camera = Camera::look_at({6, 6, 6}, {0, 0, 0}, {0, 1, 0});
    scene.camera.projection = Projection::orthographic;
    scene.camera.ortho_height = 4;
    SceneAssets assets;
    add_object(scene, assets, flat_cube(), CullMode::back);
    const Image image = render_and_resolve(View::normals, scene, assets);
    const glm::vec3 expected[3] = {{1, 0.5f, 0.5f}, {0.5f, 1, 0.5f}, {0.5f, 0.5f, 1}};
    int seen[3] = {0, 0, 0};
    for (std::size_t p = 0; p < image.pixel_count(); ++p) {
        if (image.coverage[p] == 0) continue;
        int match = -1;
        for (int k = 0; k < 3; ++k)
            if (glm::length(image.color[p] - expected[k]) < 1e-6f) match = k;
        ASSERT_GE(match, 0) << "pixel " << p << " is not a face normal of +x, +y or +z";
        ++seen[match];
    }
    // The three faces are equally foreshortened along (1, 1, 1).
    for (int k = 0; k < 3; ++k) EXPECT_GT(seen[k], 500) << k;
}

TEST(UvView, PixelCentresReadTheAnalyticUv) {
    Scene scene = pixel_scene(64, 64);
    SceneAssets assets;
    add_object(scene, assets, quad({-32, -32, 0}, {32, 32, 0}));
    for (const RasterizerKind kind : {RasterizerKind::reference, RasterizerKind::tiled}) {
        const Image image = render_and_resolve(View::uv, scene, assets, kind);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const glm::vec3 c = image.color[std::size_t(y * 64 + x)];
                ASSERT_NEAR(c.r, (x + 0.5) / 64, 1e-5);
                ASSERT_NEAR(c.g, 1 - (y + 0.5) / 64, 1e-5);
                ASSERT_EQ(c.b, 0.0f);
            }
    }
}

TEST(UvView, MeshWithoutUvsWarnsOnceAndFailsUnderStrict) {
    Scene scene = pixel_scene(16, 16);
    SceneAssets assets;
    add_object(scene, assets, quad({-8, -8, 0}, {8, 8, 0}, false));
    Diagnostics lenient;
    check_view_attributes(View::uv, scene, assets, lenient);
    EXPECT_EQ(lenient.warnings().size(), 1u);
    check_view_attributes(View::barycentric, scene, assets, lenient);
    EXPECT_EQ(lenient.warnings().size(), 1u);
    Diagnostics strict(true);
    EXPECT_THROW(check_view_attributes(View::uv, scene, assets, strict), Error);
    const Image image = render_and_resolve(View::uv, scene, assets);
    EXPECT_EQ(image.color[8 * 16 + 8], glm::vec3(0.0f));
}

TEST(BarycentricView, WeightsAreTheTrianglesAnalyticCoordinates) {
    Scene scene = pixel_scene(64, 64);
    SceneAssets assets;
    Mesh m;
    m.positions = {{-30, -25, 0}, {28, -20, 0}, {-5, 30, 0}};
    m.indices = {0, 1, 2};
    add_object(scene, assets, m);
    const Image ref = render_and_resolve(View::barycentric, scene, assets);
    const Image tiled = render_and_resolve(View::barycentric, scene, assets, RasterizerKind::tiled);
    const glm::dvec2 a(-30 + 32, 32 + 25), b(28 + 32, 32 + 20), c(-5 + 32, 32 - 30);
    const auto cross = [](glm::dvec2 u, glm::dvec2 v) { return u.x * v.y - u.y * v.x; };
    const double area = cross(b - a, c - a);
    int covered = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const std::size_t p = std::size_t(y * 64 + x);
            ASSERT_EQ(ref.color[p], tiled.color[p]);
            if (ref.coverage[p] == 0) continue;
            ++covered;
            const glm::dvec2 q(x + 0.5, y + 0.5);
            const glm::dvec3 w(cross(b - q, c - q) / area, cross(c - q, a - q) / area,
                               cross(a - q, b - q) / area);
            for (int k = 0; k < 3; ++k) ASSERT_NEAR(ref.color[p][k], w[k], 1e-5) << x << "," << y;
        }
    EXPECT_GT(covered, 1000);
}

TEST(OverdrawHeatView, LegendCellsShowTheColourOfTheirCount) {
    Framebuffer fb(200, 20, 1);
    fb.clear(glm::vec4(0));
    for (int x = 0; x < 200; ++x)
        for (int y = 0; y < 20; ++y) fb.overdraw()[fb.pixel_index(x, y)] = std::uint32_t(x / 10);
    const ViewImage heat = overdraw_heat_view(fb);
    ASSERT_EQ(heat.width, 200);
    ASSERT_EQ(heat.height, 20 + heat_legend_height);
    std::set<std::tuple<float, float, float>> distinct;
    for (int k = 0; k < heat_levels; ++k) {
        // The legend's first and last rows are pure swatch (labels sit inside).
        const int cell_x = k * 200 / heat_levels + 1;
        const glm::vec3 swatch = heat.pixels[std::size_t(20 * 200 + cell_x)];
        const glm::vec3 bottom = heat.pixels[std::size_t((heat.height - 1) * 200 + cell_x)];
        EXPECT_EQ(swatch, overdraw_heat_color(std::uint32_t(k)));
        EXPECT_EQ(bottom, swatch);
        distinct.insert({swatch.r, swatch.g, swatch.b});
    }
    EXPECT_EQ(distinct.size(), std::size_t(heat_levels));
    // Every image pixel has its count's legend colour; 9 and more share the last cell.
    for (int x = 0; x < 200; ++x) {
        const std::uint32_t count = std::uint32_t(x / 10);
        const int cell = int(std::min<std::uint32_t>(count, heat_levels - 1));
        const glm::vec3 legend = heat.pixels[std::size_t(20 * 200 + cell * 200 / heat_levels)];
        ASSERT_EQ(heat.pixels[std::size_t(5 * 200 + x)], legend) << x;
    }
}

TEST(WireframeView, EdgesAreTheProjectedTrianglesAndPixelsLieOnThem) {
    Scene scene = pixel_scene(160, 120);
    scene.camera = Camera::look_at({2.5f, 2.0f, 4.0f}, {0, 0, 0}, {0, 1, 0});
    SceneAssets assets;
    add_object(scene, assets, flat_cube(), CullMode::back);
    const std::vector<ScreenEdge> edges = scene_edges(scene, assets, 160, 120);
    ASSERT_EQ(edges.size() % 3, 0u);
    // Three faces face this camera: 6 triangles.
    EXPECT_EQ(edges.size(), 18u);

    // Each endpoint is a cube corner projected by the camera (to the 1/256 px snap).
    const glm::mat4 clip_from_world = scene.camera.clip_from_world(160.0f / 120.0f);
    std::vector<glm::dvec2> corners;
    for (const glm::vec3 p : flat_cube().positions) {
        const glm::vec4 c = clip_from_world * glm::vec4(p, 1);
        corners.emplace_back((c.x / c.w + 1) * 80.0, (1 - c.y / c.w) * 60.0);
    }
    for (const ScreenEdge& e : edges)
        for (const glm::vec2 end : {e.a, e.b}) {
            double nearest = 1e9;
            for (const glm::dvec2 c : corners)
                nearest = std::min(nearest, glm::length(glm::dvec2(end) - c));
            EXPECT_LE(nearest, 1.0 / 256);
        }

    Image image;
    image.width = 160, image.height = 120;
    image.color.assign(160 * 120, glm::vec3(0));
    draw_wireframe(edges, wire_color, image);
    int lit = 0;
    for (int y = 0; y < 120; ++y)
        for (int x = 0; x < 160; ++x) {
            if (image.color[std::size_t(y * 160 + x)] != wire_color) continue;
            ++lit;
            double nearest = 1e9;
            for (const ScreenEdge& e : edges)
                nearest = std::min(nearest, point_segment_distance({x + 0.5, y + 0.5}, e.a, e.b));
            ASSERT_LE(nearest, std::sqrt(0.5) + 1e-9) << x << "," << y;
        }
    EXPECT_GT(lit, 200);
    // And the lines have no gaps: every point along every edge has a lit pixel among its
    // pixel's eight neighbours or itself (the lines are 8-connected, one pixel wide).
    for (const ScreenEdge& e : edges)
        for (int i = 0; i <= 64; ++i) {
            const glm::vec2 p = e.a + (e.b - e.a) * (float(i) / 64);
            const int px = std::min(int(p.x), 159), py = std::min(int(p.y), 119);
            bool near_lit = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int x = std::clamp(px + dx, 0, 159), y = std::clamp(py + dy, 0, 119);
                    near_lit |= image.color[std::size_t(y * 160 + x)] == wire_color;
                }
            ASSERT_TRUE(near_lit) << p.x << "," << p.y;
        }
}

TEST(TilesView, CountsFollowEachTrianglesPixelBox) {
    // 256 × 128: 4 × 2 tiles of 64.
    Scene scene = pixel_scene(256, 128);
    SceneAssets assets;
    const auto world = [](double wx, double wy) { return glm::vec3(wx - 128, 64 - wy, 0); };
    Mesh m;
    // A small triangle inside tile 0; a long thin one across tiles 0, 1, 2 of row 0; a
    // quad (two triangles) inside tile 7 (column 3, row 1).
    m.positions = {world(10, 10),   world(10, 40),  world(40, 10),  world(50, 20),
                   world(50, 30),   world(150, 20), world(200, 70), world(200, 120),
                   world(250, 120), world(250, 70)};
    m.indices = {0, 1, 2, 3, 4, 5, 6, 7, 8, 6, 8, 9};
    add_object(scene, assets, m);
    const std::vector<std::uint32_t> counts = tile_triangle_counts(scene, assets, 256, 128);
    const std::vector<std::uint32_t> expected{2, 1, 1, 0, 0, 0, 0, 2};
    EXPECT_EQ(counts, expected);

    const ViewImage view = tiles_view(counts, 256, 128);
    const raster::TileGrid grid(256, 128);
    for (int tile = 0; tile < grid.tile_count(); ++tile) {
        const raster::TileRect r = grid.rect(tile);
        // Below the label, away from the border.
        const glm::vec3 c = view.pixels[std::size_t((r.y0 + 40) * 256 + r.x0 + 40)];
        EXPECT_EQ(c, tiles_heat_color(float(counts[std::size_t(tile)]) / 2.0f)) << tile;
    }
}

} // namespace
} // namespace brougham
