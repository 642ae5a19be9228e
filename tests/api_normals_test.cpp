// Normals in the C++ API (assets/mesh_loader.hpp, load_mesh): a mesh whose file has no normals
// is lit the same drawn by hand through the API as drawn from a scene that names it — both get
// flat normals by the `auto` rule — while the file as load_obj gives it has none, which a lit
// shader would draw as a flat silhouette.

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "brougham/assets/mesh_cache.hpp"
#include "brougham/assets/mesh_loader.hpp"
#include "brougham/math/transform.hpp"
#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/scene/scene_parser.hpp"
#include "brougham/shading/lambert_shader.hpp"

namespace brougham {
namespace {

namespace fs = std::filesystem;

// An octahedron with positions only: every face a different direction.
fs::path write_octahedron() {
    const fs::path file = fs::temp_directory_path() / "brougham_api_normals_octahedron.obj";
    std::ofstream(file) << "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
                           "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\n"
                           "f 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
    return file;
}

std::string scene_text(const fs::path& mesh) {
    return "[image]\nwidth = 80\nheight = 60\n"
           "[camera]\nposition = [1.2, 1.5, 3.0]\nlook_at = [0, 0, 0]\n"
           "[[light]]\ntype = \"directional\"\ndirection = [-0.3, -1.0, -0.5]\n"
           "[[object]]\nmesh = \"" +
           mesh.string() + "\"\norientation = { axis = [0, 1, 0], angle = 20 }\n" +
           "material = { shading = \"lambert\", color = [0.9, 0.6, 0.3] }\n";
}

bool same_colors(const Framebuffer& a, const Framebuffer& b) {
    return a.colors().size() == b.colors().size() &&
           std::memcmp(a.colors().data(), b.colors().data(),
                       a.colors().size() * sizeof(glm::vec4)) == 0;
}

// The scene's object drawn by hand with the Lambert shader the scene asks for, from `mesh`.
Framebuffer draw_by_hand(const Scene& scene, const Mesh& mesh) {
    const SceneObject& object = scene.objects[0];
    Framebuffer fb = make_framebuffer(scene);
    fb.clear(glm::vec4(scene.image.background, 1.0f));
    const glm::mat4 world_from_object = object.transform.world_from_object();
    LambertShader shader;
    shader.clip_from_object =
        scene.camera.clip_from_world(float(fb.width()) / float(fb.height())) * world_from_object;
    shader.world_from_object = world_from_object;
    shader.normal_matrix = normal_matrix_of(world_from_object);
    shader.albedo = *object.material.color;
    shader.lights.directional.push_back(
        {-glm::normalize(scene.lights[0].direction), scene.lights[0].color});
    raster::DrawStats stats;
    raster::ReferenceRasterizer{}.draw(mesh, shader, draw_settings_of(object, world_from_object, 0),
                                       fb, stats);
    return fb;
}

TEST(ApiNormals, AMeshWithoutNormalsIsLitTheSameThroughTheApiAsThroughAScene) {
    const fs::path file = write_octahedron();
    Diagnostics diagnostics;
    const Scene scene = parse_scene_text(scene_text(file), "scene.toml", diagnostics);
    MeshCache cache;
    const SceneAssets assets = load_scene_assets(scene, cache, diagnostics);
    RenderSettings settings;
    settings.rasterizer = RasterizerKind::reference;
    Framebuffer from_scene = make_framebuffer(scene);
    raster::DrawStats stats;
    render_scene(scene, assets, settings, from_scene, stats);

    const Mesh api_mesh = load_mesh(file, diagnostics);
    EXPECT_EQ(api_mesh.normals.size(), api_mesh.positions.size());
    EXPECT_TRUE(same_colors(draw_by_hand(scene, api_mesh), from_scene));

    // The file as it is has no normals: the same shader then lights nothing but its ambient.
    const Mesh raw = load_obj(file, diagnostics);
    EXPECT_TRUE(raw.normals.empty());
    EXPECT_FALSE(same_colors(draw_by_hand(scene, raw), from_scene));
    fs::remove(file);
}

TEST(ApiNormals, LoadMeshIsTheMeshTheScenePathDrawsForEveryMode) {
    const fs::path file = write_octahedron();
    Diagnostics diagnostics;
    MeshCache cache;
    for (const NormalsMode mode :
         {NormalsMode::automatic, NormalsMode::flat, NormalsMode::smooth}) {
        const Mesh api = load_mesh(file, diagnostics, mode);
        const Mesh& scene = *cache.load(file, mode, diagnostics);
        EXPECT_EQ(api.positions, scene.positions);
        EXPECT_EQ(api.normals, scene.normals);
        EXPECT_EQ(api.indices, scene.indices);
    }
    // `file` on a file without normals fails the same way on both paths.
    EXPECT_THROW((void)load_mesh(file, diagnostics, NormalsMode::file), Error);
    EXPECT_THROW((void)cache.load(file, NormalsMode::file, diagnostics), Error);
    fs::remove(file);
}

} // namespace
} // namespace brougham
