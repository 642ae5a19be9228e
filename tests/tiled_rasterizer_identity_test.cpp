// The tiled rasterizer against the reference, bit for bit, on random scenes: random triangle
// soups and meshes, random quaternion poses, near-plane crossings, huge and sub-pixel
// triangles, every cull mode, both shading models, 1× and 4× samples, odd viewport sizes.

#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"

#include <cstring>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "brougham/assets/mesh_bounds.hpp"
#include "brougham/assets/texture.hpp"
#include "brougham/math/camera.hpp"
#include "brougham/math/transform.hpp"
#include "brougham/raster/simd_target.hpp"
#include "brougham/shading/blinn_phong_shader.hpp"
#include "brougham/shading/depth_shader.hpp"
#include "brougham/shading/lambert_shader.hpp"
#include "brougham/shading/normals_shader.hpp"
#include "brougham/shading/unlit_shader.hpp"

namespace brougham {
namespace {

using Rng = std::mt19937;

float uniform(Rng& rng, float lo, float hi) {
    return std::uniform_real_distribution<float>(lo, hi)(rng);
}

Quaternion random_orientation(Rng& rng) {
    const glm::vec3 axis{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1) + 2.5f};
    return Quaternion::from_axis_angle(axis, uniform(rng, -3.14f, 3.14f));
}

// Triangles of every size: sub-pixel slivers, ordinary ones, and some that reach far past
// the viewport or behind the camera.
Mesh random_soup(Rng& rng, int triangles) {
    Mesh mesh;
    for (int t = 0; t < triangles; ++t) {
        const float size = std::pow(10.0f, uniform(rng, -3.0f, 0.5f));
        const glm::vec3 centre{uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -3, 3)};
        for (int k = 0; k < 3; ++k) {
            mesh.positions.push_back(centre + size * glm::vec3(uniform(rng, -1, 1),
                                                               uniform(rng, -1, 1),
                                                               uniform(rng, -1, 1)));
            mesh.normals.push_back({uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)});
            mesh.colors.push_back({uniform(rng, 0, 1), uniform(rng, 0, 1), uniform(rng, 0, 1)});
            mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
        }
    }
    return mesh;
}

// A closed sphere-like mesh sharing vertices (so edges are shared between triangles).
Mesh random_sphere(Rng& rng, int rings, int segments) {
    Mesh mesh;
    const float radius = uniform(rng, 0.2f, 1.5f);
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const float theta = 3.14159265f * float(r) / float(rings);
            const float phi = 2 * 3.14159265f * float(s) / float(segments);
            const glm::vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta),
                              std::sin(theta) * std::sin(phi)};
            mesh.positions.push_back(radius * n);
            mesh.normals.push_back(n);
        }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const auto at = [&](int rr, int ss) {
                return std::uint32_t(rr * segments + (ss % segments));
            };
            mesh.indices.insert(mesh.indices.end(), {at(r, s), at(r + 1, s), at(r + 1, s + 1)});
            mesh.indices.insert(mesh.indices.end(), {at(r, s), at(r + 1, s + 1), at(r, s + 1)});
        }
    return mesh;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

struct RandomScene {
    Mesh mesh;
    glm::mat4 world_from_object;
    glm::mat4 clip_from_object;
    glm::mat3 normal_matrix;
    raster::DrawSettings settings;
    int width, height, samples;
    bool lambert;
    // Lambert's uniforms: 0–2 directional and 0–2 point lights (some inside the mesh, where
    // fragments face away or sit at the light), an ambient term, and sometimes a Ka.
    LightUniforms lights;
    std::optional<glm::vec3> ambient_reflectance;
};

RandomScene make_scene(std::uint32_t seed) {
    Rng rng(seed);
    RandomScene s;
    s.width = 1 + int(rng() % 300);
    s.height = 1 + int(rng() % 200);
    s.samples = (rng() % 4 == 0) ? 4 : 1;
    s.mesh = (rng() % 2) ? random_soup(rng, 50 + int(rng() % 400))
                         : random_sphere(rng, 4 + int(rng() % 20), 6 + int(rng() % 30));
    Transform transform;
    transform.orientation = random_orientation(rng);
    transform.position = {uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1.5f, 1.5f)};
    transform.scale =
        glm::vec3(uniform(rng, 0.3f, 2.0f)) * glm::vec3(rng() % 5 == 0 ? -1.0f : 1.0f, 1.0f, 1.0f);
    Camera camera = Camera::look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
    camera.near = uniform(rng, 0.05f, 1.0f);
    camera.far = uniform(rng, 3.0f, 10.0f);
    if (rng() % 4 == 0) camera.projection = Projection::orthographic;
    s.world_from_object = transform.world_from_object();
    s.clip_from_object =
        camera.clip_from_world(float(s.width) / float(s.height)) * s.world_from_object;
    s.normal_matrix = transform.normal_matrix();
    s.settings.cull = raster::FaceCull(rng() % 3);
    s.settings.mirrored = transform.mirrors();
    s.lambert = rng() % 2;
    s.lights.ambient = glm::vec3(uniform(rng, 0, 0.2f));
    for (int k = int(rng() % 3); k > 0; --k)
        s.lights.directional.push_back(
            {glm::normalize(glm::vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), 1.0f)),
             {uniform(rng, 0, 1), uniform(rng, 0, 1), uniform(rng, 0, 1)}});
    for (int k = int(rng() % 3); k > 0; --k)
        s.lights.point.push_back({{uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2)},
                                  {uniform(rng, 0, 3), uniform(rng, 0, 3), uniform(rng, 0, 3)}});
    if (rng() % 3 == 0) s.ambient_reflectance = glm::vec3(0.2f, 0.4f, 0.6f);
    return s;
}

template <class Rasterizer>
Framebuffer draw(Rasterizer&& rasterizer, const RandomScene& s) {
    Framebuffer fb(s.width, s.height, s.samples);
    fb.clear({0.1f, 0.2f, 0.3f, 1.0f});
    raster::DrawStats stats;
    if (s.lambert) {
        LambertShader shader{
            s.clip_from_object, s.normal_matrix, {0.7f, 0.6f, 0.5f}, s.lights, s.world_from_object};
        shader.maps.ambient_reflectance = s.ambient_reflectance;
        rasterizer.draw(s.mesh, shader, s.settings, fb, stats);
        rasterizer.draw(s.mesh, shader, s.settings, fb, stats); // a second pass tests depth ties
    } else {
        rasterizer.draw(s.mesh, UnlitShader{s.clip_from_object, {1, 0.5f, 0.25f}}, s.settings, fb,
                        stats);
    }
    return fb;
}

// The random scenes of seeds [first, last] through both rasterizers; `context` names the run.
void expect_random_scenes_match(std::uint32_t first, std::uint32_t last,
                                const std::string& context) {
    const raster::ReferenceRasterizer reference;
    raster::TiledRasterizer tiled(2);
    for (std::uint32_t seed = first; seed <= last; ++seed) {
        const RandomScene scene = make_scene(seed);
        const Framebuffer expected = draw(reference, scene);
        const Framebuffer got = draw(tiled, scene);
        ASSERT_TRUE(same_bits(expected.colors(), got.colors()))
            << "colour differs, seed " << seed << context;
        ASSERT_TRUE(same_bits(expected.depths(), got.depths()))
            << "depth differs, seed " << seed << context;
        ASSERT_TRUE(same_bits(expected.overdraw(), got.overdraw()))
            << "overdraw differs, seed " << seed << context;
        ASSERT_TRUE(same_bits(expected.object_ids(), got.object_ids()))
            << "ids differ, seed " << seed << context;
    }
}

// The random scenes take both of the tiled rasterizer's ways to its clip vertices: a soup's
// vertices each serve one triangle, in index order, and are shaded as their triangles are
// assembled; a sphere's are shared, and go through the vertex stage first.
TEST(TiledRasterizerIdentity, RandomScenesTakeBothWaysToTheClipVertices) {
    int in_index_order = 0, shared = 0;
    for (std::uint32_t seed = 1; seed <= 240; ++seed)
        ++(raster::vertices_in_index_order(make_scene(seed).mesh) ? in_index_order : shared);
    EXPECT_GT(in_index_order, 50);
    EXPECT_GT(shared, 50);
    Rng rng(7);
    Mesh swapped = random_soup(rng, 3);
    std::swap(swapped.indices[4], swapped.indices[5]);
    EXPECT_FALSE(raster::vertices_in_index_order(swapped));
}

TEST(TiledRasterizerIdentity, MatchesReferenceBitForBitOnRandomScenes) {
    expect_random_scenes_match(1, 240, "");
}

// `S` with its varyings_read() and span form hidden: every plane is fitted and interpolated,
// and every fragment goes through `fragment`.
template <class S>
struct ReadingEveryVarying {
    using Varyings = typename S::Varyings;
    S shader;
    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return shader.vertex(in);
    }
    std::optional<glm::vec4> fragment(const raster::Fragment<Varyings>& f) const {
        return shader.fragment(f);
    }
};

template <class S>
void expect_reading_less_changes_nothing(const RandomScene& s, const S& shader, const char* name,
                                         std::uint32_t seed) {
    raster::DrawStats stats;
    Framebuffer expected(s.width, s.height, s.samples), got(s.width, s.height, s.samples);
    raster::ReferenceRasterizer{}.draw(s.mesh, ReadingEveryVarying<S>{shader}, s.settings, expected,
                                       stats);
    raster::TiledRasterizer(2).draw(s.mesh, shader, s.settings, got, stats);
    EXPECT_TRUE(same_bits(expected.colors(), got.colors())) << name << ", seed " << seed;
    EXPECT_TRUE(same_bits(expected.depths(), got.depths())) << name << ", seed " << seed;
}

// Set-up fits planes only for the varyings a shader reads (varyings_read_by): each built-in
// shader, with and without a texture and point lights, drawn that way by the tiled rasterizer
// gives the bits of the same shader reading every varying through the reference.
TEST(TiledRasterizerIdentity, FittingOnlyTheVaryingsAShaderReadsChangesNoBit) {
    EXPECT_EQ(LambertShader{}.varyings_read(), surface_normal_read | surface_color_read)
        << "no texture and no point light: no uv and no world position";
    const Texture checker(2, 2, {{1, 1, 1, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {1, 1, 1, 1}});
    for (std::uint32_t seed = 3000; seed < 3040; ++seed) {
        RandomScene s = make_scene(seed);
        Rng rng(seed);
        for (const glm::vec3& p : s.mesh.positions) s.mesh.uvs.push_back({p.x + p.z, p.y});
        SurfaceMaps maps;
        if (seed % 2) maps.color_texture = &checker;
        LambertShader lambert{
            s.clip_from_object, s.normal_matrix, {0.7f, 0.6f, 0.5f}, s.lights, s.world_from_object};
        lambert.maps = maps;
        expect_reading_less_changes_nothing(s, lambert, "lambert", seed);
        const BlinnPhongShader blinn_phong{
            s.clip_from_object, s.world_from_object, s.normal_matrix, {0, 0, 3}, {0.7f, 0.6f, 0.5f},
            {0.5f, 0.5f, 0.5f}, uniform(rng, 1, 64), s.lights,        maps};
        expect_reading_less_changes_nothing(s, blinn_phong, "blinn-phong", seed);
        expect_reading_less_changes_nothing(
            s, UnlitShader{s.clip_from_object, {1, 0.5f, 0.25f}, maps}, "unlit", seed);
        expect_reading_less_changes_nothing(
            s, NormalsShader{s.clip_from_object, s.normal_matrix, maps}, "normals", seed);
        if (HasFailure()) return;
    }
}

TEST(TiledRasterizerIdentity, SameBitsForAnyThreadCount) {
    for (std::uint32_t seed = 1000; seed < 1030; ++seed) {
        const RandomScene scene = make_scene(seed);
        const Framebuffer one = draw(raster::TiledRasterizer(1), scene);
        for (const int threads : {2, 3, 7}) {
            const Framebuffer many = draw(raster::TiledRasterizer(threads), scene);
            ASSERT_TRUE(same_bits(one.colors(), many.colors()))
                << "seed " << seed << ", threads " << threads;
            ASSERT_TRUE(same_bits(one.depths(), many.depths()))
                << "seed " << seed << ", threads " << threads;
        }
    }
}

// The shadow pass and the shadowed frame of a random scene under a light from `direction`:
// the map drawn by `rasterizer` over the mesh's world bounds, then Lambert with it.
template <class Rasterizer>
std::pair<Framebuffer, std::vector<float>>
draw_shadowed(Rasterizer&& rasterizer, const RandomScene& s, glm::vec3 direction, int map_size) {
    const MeshBounds b = mesh_bounds(s.mesh);
    std::vector<glm::vec3> corners;
    for (int c = 0; c < 8; ++c)
        corners.push_back(glm::vec3(s.world_from_object * glm::vec4(c & 1 ? b.max.x : b.min.x,
                                                                    c & 2 ? b.max.y : b.min.y,
                                                                    c & 4 ? b.max.z : b.min.z, 1)));
    const std::optional<ShadowCamera> camera = fit_shadow_camera(direction, corners, map_size);
    Framebuffer depth(map_size, map_size, 1);
    raster::DrawStats stats;
    rasterizer.draw(s.mesh, DepthShader{camera->clip_from_world * s.world_from_object}, s.settings,
                    depth, stats);
    const ShadowMap map(*camera, depth.depths());
    LightUniforms lights{
        {0.05f, 0.05f, 0.05f}, {{-glm::normalize(direction), {1, 1, 1}, &map}}, {}};
    const LambertShader shader{
        s.clip_from_object, s.normal_matrix, {0.7f, 0.6f, 0.5f}, lights, s.world_from_object};
    Framebuffer fb(s.width, s.height, s.samples);
    fb.clear({0.1f, 0.2f, 0.3f, 1.0f});
    rasterizer.draw(s.mesh, shader, s.settings, fb, stats);
    return {std::move(fb), depth.depths()};
}

TEST(TiledRasterizerIdentity, ShadowMapsAndShadowedFramesMatchAcrossRasterizersAndThreads) {
    const raster::ReferenceRasterizer reference;
    for (std::uint32_t seed = 2000; seed < 2060; ++seed) {
        const RandomScene scene = make_scene(seed);
        Rng rng(seed);
        const glm::vec3 direction{uniform(rng, -1, 1), uniform(rng, -1, -0.1f),
                                  uniform(rng, -1, 1)};
        const int map_size = 64 + int(rng() % 200);
        const auto [expected, expected_map] = draw_shadowed(reference, scene, direction, map_size);
        for (const int threads : {1, 2, 3}) {
            const auto [got, got_map] =
                draw_shadowed(raster::TiledRasterizer(threads), scene, direction, map_size);
            ASSERT_TRUE(same_bits(expected_map, got_map))
                << "map, seed " << seed << ", threads " << threads;
            ASSERT_TRUE(same_bits(expected.colors(), got.colors()))
                << "colour, seed " << seed << ", threads " << threads;
        }
    }
}

// A frame of several draws through the frame interface (begin_frame, draws, end_frame), whose
// shaders alternately never discard and discard through a cut-out texture: at 1× the tiled
// rasterizer shades each run of non-discarding draws deferred, once per pixel after every depth
// test, and a discarding draw at once, in between. Big soups overlap many times over, so most
// tiles take the deferred path.
void expect_mixed_frames_match(std::uint32_t first, std::uint32_t last,
                               const std::string& context) {
    // A cut-out: alpha 0 and 1 in a fine checker, so about half the fragments are discarded.
    std::vector<glm::vec4> texels(16 * 16);
    for (int i = 0; i < 16 * 16; ++i)
        texels[std::size_t(i)] = {0.9f, 0.8f, 0.7f, ((i % 16 + i / 16) % 2) ? 1.0f : 0.0f};
    const Texture cut_out(16, 16, texels);
    raster::ReferenceRasterizer reference;
    raster::TiledRasterizer tiled(2);
    for (std::uint32_t seed = first; seed <= last; ++seed) {
        RandomScene s = make_scene(seed);
        for (const glm::vec3& p : s.mesh.positions) s.mesh.uvs.push_back({p.x + p.z, p.y});
        const raster::FrameSpec spec{s.width, s.height, s.samples, {0.1f, 0.2f, 0.3f, 1.0f}};
        Framebuffer expected(s.width, s.height, s.samples), got(s.width, s.height, s.samples);
        for (const bool is_tiled : {false, true}) {
            raster::FrameOutputs outputs;
            outputs.framebuffer = is_tiled ? &got : &expected;
            raster::DrawStats stats;
            const auto draws = [&](auto& rasterizer) {
                rasterizer.begin_frame(spec, outputs);
                for (int d = 0; d < 4; ++d) {
                    LambertShader shader{s.clip_from_object,
                                         s.normal_matrix,
                                         {0.7f, 0.6f, 0.5f},
                                         s.lights,
                                         s.world_from_object};
                    if (d % 2) shader.maps.color_texture = &cut_out;
                    raster::DrawSettings settings = s.settings;
                    settings.object_id = std::uint32_t(d + 1);
                    rasterizer.draw(s.mesh, shader, settings, stats);
                }
                rasterizer.end_frame(stats);
            };
            if (is_tiled)
                draws(tiled);
            else
                draws(reference);
        }
        ASSERT_TRUE(same_bits(expected.colors(), got.colors()))
            << "colour, seed " << seed << context;
        ASSERT_TRUE(same_bits(expected.depths(), got.depths()))
            << "depth, seed " << seed << context;
        ASSERT_TRUE(same_bits(expected.overdraw(), got.overdraw()))
            << "overdraw, seed " << seed << context;
        ASSERT_TRUE(same_bits(expected.object_ids(), got.object_ids()))
            << "ids, seed " << seed << context;
    }
}

TEST(TiledRasterizerIdentity, FramesMixingDeferredAndDiscardingDrawsMatchTheReference) {
    expect_mixed_frames_match(4000, 4039, "");
}

// The dispatched kernels (raster/simd_target.hpp) at every target this CPU runs, the scalar one
// included: the same bits as the reference at each.
TEST(TiledRasterizerIdentity, EverySimdTargetGivesTheReferenceBits) {
    const std::vector<std::string> targets = raster::available_simd_targets();
    ASSERT_FALSE(targets.empty());
    EXPECT_EQ(targets.back(), "scalar") << "the scalar target is always there";
    for (const std::string& target : targets) {
        raster::use_simd_target(target);
        ASSERT_EQ(raster::simd_target_in_use(), target);
        expect_random_scenes_match(5000, 5059, ", SIMD target " + target);
        expect_mixed_frames_match(5100, 5119, ", SIMD target " + target);
        if (HasFailure()) break;
    }
    raster::use_simd_target("best");
    EXPECT_EQ(raster::simd_target_in_use(), targets.front());
    raster::use_simd_target("scalar");
    EXPECT_THROW(raster::use_simd_target("mmx"), std::invalid_argument);
    EXPECT_EQ(raster::simd_target_in_use(), "scalar") << "a bad name changes nothing";
    raster::use_simd_target("best");
}

// Triangles exactly on tile boundaries and spanning many tiles, on a viewport that is not a
// multiple of 64.
TEST(TiledRasterizerIdentity, TileBoundariesAndOddViewports) {
    const int width = 64 * 3 + 17, height = 64 * 2 + 5;
    Mesh mesh;
    const auto ndc = [&](float x, float y) {
        return glm::vec3((x - 0.5f * width) / (0.5f * width), (0.5f * height - y) / (0.5f * height),
                         0);
    };
    const float xs[] = {0, 63.5f, 64, 64.5f, 128, 192, float(width)};
    for (float x0 : xs)
        for (float x1 : xs) {
            if (x1 <= x0) continue;
            mesh.positions.insert(mesh.positions.end(),
                                  {ndc(x0, 0), ndc(x0, float(height)), ndc(x1, 64)});
            const std::uint32_t b = std::uint32_t(mesh.positions.size() - 3);
            mesh.indices.insert(mesh.indices.end(), {b, b + 1, b + 2});
        }
    for (const int samples : {1, 4}) {
        Framebuffer expected(width, height, samples), got(width, height, samples);
        raster::DrawStats stats;
        raster::DrawSettings settings;
        settings.cull = raster::FaceCull::none;
        raster::ReferenceRasterizer{}.draw(mesh, UnlitShader{}, settings, expected, stats);
        raster::TiledRasterizer(3).draw(mesh, UnlitShader{}, settings, got, stats);
        EXPECT_TRUE(same_bits(expected.overdraw(), got.overdraw())) << samples << " samples";
        EXPECT_TRUE(same_bits(expected.colors(), got.colors())) << samples << " samples";
    }
}

} // namespace
} // namespace brougham
