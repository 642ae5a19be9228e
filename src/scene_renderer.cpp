#include "brougham/scene_renderer.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"
#include "brougham/shaders/lambert_shader.hpp"
#include "brougham/shaders/normals_shader.hpp"
#include "brougham/shaders/unlit_shader.hpp"
#include "brougham/transform.hpp"

namespace brougham {

namespace {

// The lights as the shaders want them: ambient summed, directional as radiance toward-light.
struct SceneLighting {
    glm::vec3 ambient{0, 0, 0};
    std::vector<DirectionalLightUniform> directional;
};

SceneLighting lighting_of(const Scene& scene) {
    SceneLighting lighting;
    for (const Light& light : scene.lights) {
        const glm::vec3 radiance = light.color * light.intensity;
        switch (light.type) {
        case LightType::ambient:
            lighting.ambient += radiance;
            break;
        case LightType::directional:
            lighting.directional.push_back({-glm::normalize(light.direction), radiance});
            break;
        case LightType::point:
            break; // drawn by the Blinn-Phong path once it lands
        }
    }
    return lighting;
}

// The object's colour: the scene's override, else the MTL's Kd, else the default grey.
glm::vec3 base_color(const SceneObject& object, const Mesh& mesh) {
    if (object.material.color) return *object.material.color;
    for (const MaterialRange& range : mesh.material_ranges)
        if (range.material >= 0) return mesh.materials[std::size_t(range.material)].diffuse;
    return {0.8f, 0.8f, 0.8f};
}

raster::FaceCull face_cull(CullMode mode) {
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

template <class Rasterizer>
void draw_objects(const Rasterizer& rasterizer, const Scene& scene, const SceneAssets& assets,
                  const RenderSettings& settings, Framebuffer& fb, raster::DrawStats& stats) {
    const float aspect = float(fb.width()) / float(fb.height());
    const glm::mat4 clip_from_world = scene.camera.clip_from_world(aspect);
    const SceneLighting lighting = lighting_of(scene);

    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        const Mesh& mesh = *assets.objects[i].mesh;
        const glm::mat4 world_from_object =
            object.transform.world_from_object() * assets.objects[i].object_from_mesh;
        const glm::mat4 clip_from_object = clip_from_world * world_from_object;
        const glm::mat3 normal_matrix = normal_matrix_of(world_from_object);

        raster::DrawSettings draw;
        draw.cull = face_cull(object.cull);
        draw.mirrored = glm::determinant(glm::mat3(world_from_object)) < 0;
        draw.object_id = std::uint32_t(i + 1);

        const Shading shading = settings.shading == ShadingOverride::normals
                                    ? Shading::normals
                                    : object.material.shading.value_or(Shading::lambert);
        switch (shading) {
        case Shading::unlit:
            rasterizer.draw(mesh, UnlitShader{clip_from_object, base_color(object, mesh)}, draw, fb,
                            stats);
            break;
        case Shading::normals:
            rasterizer.draw(mesh, NormalsShader{clip_from_object, normal_matrix}, draw, fb, stats);
            break;
        case Shading::lambert:
        case Shading::blinn_phong:
            rasterizer.draw(mesh,
                            LambertShader{clip_from_object, normal_matrix, base_color(object, mesh),
                                          lighting.ambient, lighting.directional},
                            draw, fb, stats);
            break;
        }
    }
}

} // namespace

int rasterizer_thread_count(int requested) {
    return raster::TiledRasterizer(requested).threads();
}

Framebuffer make_framebuffer(const Scene& scene) {
    return Framebuffer(scene.image.width, scene.image.height, scene.image.samples);
}

void render_scene(const Scene& scene, const SceneAssets& assets, const RenderSettings& settings,
                  Framebuffer& fb, raster::DrawStats& stats) {
    fb.clear(glm::vec4(scene.image.background, 1.0f));
    if (settings.rasterizer == RasterizerKind::reference) {
        draw_objects(raster::ReferenceRasterizer{}, scene, assets, settings, fb, stats);
    } else {
        const raster::TiledRasterizer tiled(settings.threads);
        draw_objects(tiled, scene, assets, settings, fb, stats);
    }
}

} // namespace brougham
