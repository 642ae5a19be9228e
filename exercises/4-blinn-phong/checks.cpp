// Exercise 4's checks (ctest -L exercise-4): student::MyBlinnPhong against brougham's
// BlinnPhongShader — the uniforms `from` takes, vertex() exactly, fragment() on random
// fragments and on the cases where a plausible mistake shows, and a whole scene drawn through
// the registry. Colours are compared within 1024 ULPs of the larger of the two values (or of
// 1/1024, near black): a sound shader written otherwise than brougham's differs from it by a
// few ULPs in n·h, which pow(n·h, Ns) multiplies by Ns (up to 128 here); 1024 ULPs, about 1e-4
// of the value, is still far finer than one step of an 8-bit image.

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "brougham/assets/mesh_cache.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/scene/scene_parser.hpp"
#include "brougham/shading/blinn_phong_shader.hpp"
#include "check_support.hpp"
#include "my_blinn_phong.hpp"

namespace {

using brougham::BlinnPhongShader;
using brougham::LightUniforms;
using student::MyBlinnPhong;
using Varyings = brougham::SurfaceVaryings;

constexpr float ulps = 1024;

bool close(float mine, float theirs) {
    const float scale = std::max({std::fabs(mine), std::fabs(theirs), 1.0f / 1024});
    return std::fabs(mine - theirs) <= ulps * exercise::ulp_of(scale);
}

std::string text(const std::optional<glm::vec4>& c) {
    if (!c) return "discarded";
    std::ostringstream out;
    out.precision(9);
    out << "(" << c->r << ", " << c->g << ", " << c->b << ", " << c->a << ")";
    return out.str();
}

BlinnPhongShader broughams(const MyBlinnPhong& s) {
    return {s.clip_from_object,
            s.world_from_object,
            s.normal_matrix,
            s.camera_position,
            s.albedo,
            s.specular,
            s.shininess,
            s.lights,
            s.maps};
}

// A fragment as the rasterizer hands it over (no texture reads its gradients here).
brougham::raster::Fragment<Varyings> fragment_at(const Varyings& v, bool front_facing = true) {
    static const std::array<brougham::raster::Plane, 11> planes{};
    auto f = brougham::raster::detail::FragmentFactory::make<Varyings>(
        {10.5f, 20.5f}, front_facing, planes.data(), &planes[0], 1.0f);
    f.varyings = v;
    return f;
}

// The same fragment through both shaders, colour by colour.
void expect_same_colour(const MyBlinnPhong& shader, const Varyings& v, bool front_facing = true,
                        const std::string& what = "") {
    const auto f = fragment_at(v, front_facing);
    const std::optional<glm::vec4> mine = shader.fragment(f);
    const std::optional<glm::vec4> theirs = broughams(shader).fragment(f);
    ASSERT_EQ(mine.has_value(), theirs.has_value()) << what;
    if (!theirs) return;
    for (int c = 0; c < 4; ++c)
        ASSERT_TRUE(close((*mine)[c], (*theirs)[c]))
            << what << "\nyours:    " << text(mine) << "\nbrougham: " << text(theirs)
            << "\n(normal " << exercise::text(v.normal) << ", at "
            << exercise::text(v.world_position) << ", eye "
            << exercise::text(shader.camera_position) << ", Ns " << shader.shininess << ")";
}

// A shader with one directional light, white, and a white highlight.
MyBlinnPhong one_light(glm::vec3 to_light, glm::vec3 eye, float shininess = 32) {
    MyBlinnPhong s;
    s.camera_position = eye;
    s.albedo = {0.6f, 0.4f, 0.3f};
    s.specular = {0.5f, 0.5f, 0.5f};
    s.shininess = shininess;
    s.lights.ambient = {0.05f, 0.05f, 0.05f};
    s.lights.directional.push_back({glm::normalize(to_light), {1, 1, 1}});
    return s;
}

Varyings surface(glm::vec3 position, glm::vec3 normal) {
    return {position, normal, {0, 0}, {1, 1, 1}};
}

TEST(Exercise4, FromTakesTheDrawsMatricesTheMaterialAndTheLights) {
    brougham::ResolvedMaterial material;
    material.diffuse = {0.7f, 0.2f, 0.1f};
    material.specular = {0.3f, 0.4f, 0.5f};
    material.shininess = 77;
    LightUniforms lights;
    lights.ambient = {0.1f, 0.2f, 0.3f};
    lights.point.push_back({{1, 2, 3}, {4, 5, 6}});
    const glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3));
    const brougham::ShaderInputs in{
        glm::mat4(2.0f), world,
        glm::mat3(3.0f), {4, 5, 6},
        material,        brougham::surface_maps(material),
        lights,          brougham::ShaderParameters("my-blinn-phong", {}, {})};
    const MyBlinnPhong s = MyBlinnPhong::from(in);
    EXPECT_EQ(s.clip_from_object, glm::mat4(2.0f));
    EXPECT_EQ(s.world_from_object, world);
    EXPECT_EQ(s.normal_matrix, glm::mat3(3.0f));
    EXPECT_EQ(s.camera_position, glm::vec3(4, 5, 6));
    EXPECT_EQ(s.albedo, material.diffuse);
    EXPECT_EQ(s.specular, material.specular) << "Ks is the material's specular";
    EXPECT_EQ(s.shininess, 77.0f) << "Ns is the material's shininess";
    EXPECT_EQ(s.lights.ambient, lights.ambient);
    ASSERT_EQ(s.lights.point.size(), 1u);
    EXPECT_EQ(s.lights.point[0].position, lights.point[0].position);
}

TEST(Exercise4, VertexGivesTheClipPositionAndTheSurfaceVaryings) {
    exercise::Random random(41);
    for (int i = 0; i < 1000; ++i) {
        MyBlinnPhong s;
        s.world_from_object = glm::rotate(glm::translate(glm::mat4(1.0f), random.vec3(-5, 5)),
                                          random.uniform(0, 6), random.direction());
        s.clip_from_object = glm::perspective(0.8f, 1.5f, 0.1f, 50.0f) *
                             glm::lookAt(glm::vec3(0, 1, 8), glm::vec3(0), glm::vec3(0, 1, 0)) *
                             s.world_from_object;
        s.normal_matrix = glm::transpose(glm::inverse(glm::mat3(s.world_from_object)));
        brougham::raster::VertexAttributes a;
        a.position = random.vec3(-2, 2);
        a.normal = random.direction();
        a.uv = {random.uniform(0, 1), random.uniform(0, 1)};
        a.color = random.vec3(0, 1);
        const auto mine = s.vertex(a);
        const auto theirs = brougham::shade_surface_vertex(a, s.clip_from_object,
                                                           s.world_from_object, s.normal_matrix);
        ASSERT_LE(glm::length(mine.clip_position - theirs.clip_position), 1e-4f)
            << "the clip position is clip_from_object · (position, 1)";
        ASSERT_LE(glm::length(mine.varyings.world_position - theirs.varyings.world_position), 1e-4f)
            << "world_position is world_from_object · (position, 1)";
        ASSERT_LE(glm::length(mine.varyings.normal - theirs.varyings.normal), 1e-4f)
            << "the normal is normal_matrix · normal (the inverse transpose)";
        ASSERT_EQ(mine.varyings.uv, theirs.varyings.uv);
        ASSERT_EQ(mine.varyings.color, theirs.varyings.color);
    }
}

TEST(Exercise4, MatchesBroughamsBlinnPhongOnRandomFragments) {
    exercise::Random random(42);
    for (int i = 0; i < exercise::random_cases; ++i) {
        MyBlinnPhong s;
        s.camera_position = random.vec3(-10, 10);
        s.albedo = random.vec3(0, 1);
        s.specular = random.vec3(0, 1);
        s.shininess = random.uniform(1, 128);
        s.lights.ambient = random.vec3(0, 0.2f);
        for (int l = int(random.integer(0, 2)); l > 0; --l)
            s.lights.directional.push_back({random.direction(), random.vec3(0, 2)});
        for (int l = int(random.integer(0, 2)); l > 0; --l)
            s.lights.point.push_back({random.vec3(-6, 6), random.vec3(0, 20)});
        const Varyings v =
            surface(random.vec3(-3, 3), random.direction() * random.uniform(0.5f, 2));
        expect_same_colour(s, v, random.integer(0, 3) != 0, "case " + std::to_string(i));
        if (HasFatalFailure()) return;
    }
}

// Blinn-Phong's highlight needs the light on the lit side, [n·l > 0]: a light behind the
// surface gives no highlight, even where n·h > 0.
TEST(Exercise4, NoHighlightFromALightBehindTheSurface) {
    // n up; the light just below the horizon; the eye above, so h = normalize(l + v) is above.
    const MyBlinnPhong s = one_light({1, -0.1f, 0}, {-1, 3, 0}, 4);
    expect_same_colour(s, surface({0, 0, 0}, {0, 1, 0}), true, "light behind the surface");
}

// The highlight is max(0, n·h)^Ns with the half vector h, not Phong's max(0, r·v)^Ns with the
// reflected ray r: the two peak in the same place but differ everywhere else.
TEST(Exercise4, TheHighlightUsesTheHalfVectorNotTheReflection) {
    for (const float ns : {4.0f, 32.0f})
        for (const glm::vec3 eye :
             {glm::vec3(-1, 2, 0.5f), glm::vec3(0.3f, 1, 1), glm::vec3(2, 1, 0)})
            expect_same_colour(one_light({1, 1, 0}, eye, ns), surface({0, 0, 0}, {0, 1, 0}), true,
                               "Ns " + std::to_string(ns));
}

// v runs from the surface point to the eye, and the normal is renormalized after
// interpolation: an interpolated normal is shorter than 1.
TEST(Exercise4, TheViewVectorRunsFromTheSurfaceToTheEye) {
    const MyBlinnPhong s = one_light({0.3f, 1, 0.2f}, {0.5f, 4, 3}, 64);
    for (const glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(2, 0, -1), glm::vec3(-3, 0, 2)})
        expect_same_colour(s, surface(p, {0, 0.6f, 0}), true, "a point away from the origin");
}

TEST(Exercise4, ABackFaceIsLitFromItsOwnSide) {
    const MyBlinnPhong s = one_light({0, -1, 0.3f}, {0, -3, 1}, 16);
    expect_same_colour(s, surface({0, 0, 0}, {0, 1, 0}), false, "a back face seen from below");
}

TEST(Exercise4, PointLightsFallOffAsOneOverDistanceSquared) {
    MyBlinnPhong s = one_light({0, 1, 0}, {0, 2, 4}, 24);
    s.lights.directional.clear();
    s.lights.point.push_back({{1, 2, 1}, {6, 5, 4}});
    for (const glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 1), glm::vec3(-2, 0, 3)})
        expect_same_colour(s, surface(p, {0, 1, 0}), true, "a point light");
}

// Drawn from a scene by name through the registry: every pixel within the same tolerance as
// brougham's own Blinn-Phong drawing the same scene.
TEST(Exercise4, DrawsAScenesMaterialThroughTheRegistryAsBroughamsBlinnPhongDoes) {
    brougham::ShaderRegistry shaders;
    shaders.add<MyBlinnPhong>("my-blinn-phong");
    const auto render = [&](const char* shading) {
        brougham::Diagnostics diagnostics;
        const std::string sphere =
            std::string(EXERCISE_SOURCE_DIR) + "/../scenes/meshes/uv_sphere.obj";
        const brougham::Scene scene = brougham::parse_scene_text(
            std::string("[image]\nwidth = 96\nheight = 64\n[camera]\nposition = [0.5, 0.8, 3]\n"
                        "look_at = [0, 0, 0]\n[[light]]\ndirection = [-0.4, -1, -0.6]\n"
                        "[[light]]\ntype = \"point\"\nposition = [1.5, 1, 2]\nintensity = 4\n"
                        "[[object]]\nmesh = \"") +
                sphere + "\"\nmaterial = { shading = \"" + shading +
                "\", color = [0.8, 0.3, 0.2], specular = [0.6, 0.6, 0.6], shininess = 48 }\n",
            "sphere.toml", diagnostics, {}, shaders.catalog());
        brougham::MeshCache meshes;
        const brougham::SceneAssets assets =
            brougham::load_scene_assets(scene, meshes, diagnostics);
        brougham::RenderSettings settings;
        settings.rasterizer = brougham::RasterizerKind::reference;
        brougham::Framebuffer fb = brougham::make_framebuffer(scene);
        brougham::raster::DrawStats stats;
        brougham::SceneRenderer(settings, shaders).render(scene, assets, fb, stats);
        return fb.colors();
    };
    const auto mine = render("my-blinn-phong"), theirs = render("blinn-phong");
    ASSERT_EQ(mine.size(), theirs.size());
    for (std::size_t i = 0; i < mine.size(); ++i)
        for (int c = 0; c < 3; ++c)
            ASSERT_TRUE(close(mine[i][c], theirs[i][c]))
                << "pixel " << i % 96 << ", " << i / 96 << ": yours " << text(mine[i])
                << ", brougham's " << text(theirs[i]);
}

} // namespace
