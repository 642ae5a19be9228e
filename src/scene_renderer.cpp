#include "brougham/scene_renderer.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "brougham/lighting.hpp"
#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"
#include "brougham/shaders/blinn_phong_shader.hpp"
#include "brougham/shaders/lambert_shader.hpp"
#include "brougham/shaders/normals_shader.hpp"
#include "brougham/shaders/unlit_shader.hpp"
#include "brougham/transform.hpp"

namespace brougham {

namespace {

// What one draw of one material range needs besides the material.
struct ObjectDraw {
    glm::mat4 clip_from_object;
    glm::mat4 world_from_object;
    glm::mat3 normal_matrix;
    glm::vec3 camera_position;
    raster::DrawSettings settings;
};

// One material range with the shader its material asks for (or the normals view).
template <class Rasterizer>
void draw_range(const Rasterizer& rasterizer, const Mesh& mesh, const ResolvedMaterial& material,
                const LightUniforms& lights, const ObjectDraw& d, ShadingOverride view,
                Framebuffer& fb, raster::DrawStats& stats) {
    const SurfaceMaps maps = material.maps();
    const Shading shading = view == ShadingOverride::normals ? Shading::normals : material.shading;
    switch (shading) {
    case Shading::unlit:
        rasterizer.draw(mesh, UnlitShader{d.clip_from_object, material.diffuse, maps}, d.settings,
                        fb, stats);
        break;
    case Shading::normals:
        rasterizer.draw(mesh, NormalsShader{d.clip_from_object, d.normal_matrix, maps}, d.settings,
                        fb, stats);
        break;
    case Shading::lambert:
        rasterizer.draw(mesh,
                        LambertShader{d.clip_from_object, d.normal_matrix, material.diffuse, lights,
                                      d.world_from_object, maps},
                        d.settings, fb, stats);
        break;
    case Shading::blinn_phong:
        rasterizer.draw(mesh,
                        BlinnPhongShader{d.clip_from_object, d.world_from_object, d.normal_matrix,
                                         d.camera_position, material.diffuse, material.specular,
                                         material.shininess, lights, maps},
                        d.settings, fb, stats);
        break;
    }
}

template <class Rasterizer>
void draw_objects(const Rasterizer& rasterizer, const Scene& scene, const SceneAssets& assets,
                  const RenderSettings& settings, Framebuffer& fb, raster::DrawStats& stats) {
    const float aspect = float(fb.width()) / float(fb.height());
    const glm::mat4 clip_from_world = scene.camera.clip_from_world(aspect);
    const LightUniforms lights = light_uniforms(scene.lights);
    const glm::vec3 camera_position = scene.camera.position;

    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        const ObjectAssets& loaded = assets.objects[i];
        const Mesh& mesh = *loaded.mesh;
        ObjectDraw d;
        d.world_from_object = world_from_object_of(object, loaded);
        d.clip_from_object = clip_from_world * d.world_from_object;
        d.normal_matrix = normal_matrix_of(d.world_from_object);
        d.camera_position = camera_position;
        d.settings.cull = face_cull_of(object.cull);
        d.settings.mirrored = glm::determinant(glm::mat3(d.world_from_object)) < 0;
        d.settings.object_id = std::uint32_t(i + 1);

        // One draw per material range, in order (a mesh without ranges is one default draw).
        if (mesh.material_ranges.empty()) {
            draw_range(rasterizer, mesh, loaded.materials.fallback, lights, d, settings.shading, fb,
                       stats);
            continue;
        }
        for (const MaterialRange& range : mesh.material_ranges) {
            d.settings.first_triangle = range.first_triangle;
            d.settings.triangle_count = range.triangle_count;
            draw_range(rasterizer, mesh, loaded.materials.of(range.material), lights, d,
                       settings.shading, fb, stats);
        }
    }
}

} // namespace

raster::FaceCull face_cull_of(CullMode mode) {
    switch (mode) {
    case CullMode::back:
        return raster::FaceCull::back;
    case CullMode::front:
        return raster::FaceCull::front;
    case CullMode::none:
        return raster::FaceCull::none;
    }
    return raster::FaceCull::back;
}

int rasterizer_thread_count(int requested) {
    return raster::TiledRasterizer(requested).threads();
}

Framebuffer make_framebuffer(const Scene& scene) {
    return Framebuffer(scene.image.width, scene.image.height, scene.image.samples);
}

void render_scene(const Scene& scene, const SceneAssets& assets, const RenderSettings& settings,
                  Framebuffer& fb, raster::DrawStats& stats) {
    fb.clear(glm::vec4(scene.image.background, 1.0f), settings.threads);
    if (settings.rasterizer == RasterizerKind::reference) {
        draw_objects(raster::ReferenceRasterizer{}, scene, assets, settings, fb, stats);
    } else {
        const raster::TiledRasterizer tiled(settings.threads);
        draw_objects(tiled, scene, assets, settings, fb, stats);
    }
}

} // namespace brougham
