#include "brougham/render/scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <tbb/task_arena.h>

#include "brougham/assets/mesh_bounds.hpp"
#include "brougham/core/cpu_quota.hpp"
#include "brougham/core/stopwatch.hpp"
#include "brougham/math/transform.hpp"
#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"
#include "brougham/render/rasterizer_choice.hpp"
#include "brougham/render/shader_registry.hpp"
#include "brougham/shading/depth_shader.hpp"
#include "brougham/shading/lighting.hpp"
#include "brougham/shading/normals_shader.hpp"
#include "brougham/shading/shadow_map.hpp"

namespace brougham {

namespace {

// The scene's lights as the shaders' uniforms (shading/lighting.hpp), in scene order.
LightUniforms light_uniforms(std::span<const Light> lights) {
    LightUniforms out;
    for (const Light& light : lights) {
        const glm::vec3 radiance = light.color * light.intensity;
        switch (light.type) {
        case LightType::ambient:
            out.ambient += radiance;
            break;
        case LightType::directional:
            out.directional.push_back({-glm::normalize(light.direction), radiance});
            break;
        case LightType::point:
            out.point.push_back({light.position, radiance});
            break;
        }
    }
    return out;
}

// What one draw of one material range needs besides the material.
struct ObjectDraw {
    glm::mat4 clip_from_object;
    glm::mat4 world_from_object;
    glm::mat3 normal_matrix;
    glm::vec3 camera_position;
    raster::DrawSettings settings;
};

// One material range with the shader its material names in the registry (or the normals
// override's built-in normals shader).
template <class Rasterizer>
void draw_range(Rasterizer& rasterizer, const ShaderRegistry& shaders, const Mesh& mesh,
                const ResolvedMaterial& material, const LightUniforms& lights, const ObjectDraw& d,
                ShadingOverride view, const SceneObject& object, std::size_t index,
                raster::DrawStats& stats) {
    const SurfaceMaps maps = surface_maps(material);
    if (view == ShadingOverride::normals) {
        rasterizer.draw(mesh, NormalsShader{d.clip_from_object, d.normal_matrix, maps}, d.settings,
                        stats);
        return;
    }
    const ShaderDraws* draws = shaders.find(material.shading);
    if (!draws)
        throw Error(object.where, "object." + std::to_string(index) + ".material.shading: '" +
                                      material.shading +
                                      "' is not a shader this renderer's registry holds");
    const ShaderSchema& schema = *shaders.catalog().schema(material.shading);
    const ShaderInputs in{d.clip_from_object,
                          d.world_from_object,
                          d.normal_matrix,
                          d.camera_position,
                          material,
                          maps,
                          lights,
                          ShaderParameters(material.shading, schema, material.parameters)};
    draws->draw(rasterizer, mesh, in, d.settings, stats);
}

// The world-space corners of every object's mesh bounds: what shadow cameras are fitted to.
std::vector<glm::vec3> caster_corners(const Scene& scene, const SceneAssets& assets,
                                      const ReferenceHooks& hooks) {
    std::vector<glm::vec3> corners;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const MeshBounds bounds = mesh_bounds(*assets.objects[i].mesh);
        if (bounds.empty) continue;
        const glm::mat4 world_from_object =
            world_from_object_of(scene.objects[i], assets.objects[i], hooks);
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 p{c & 1 ? bounds.max.x : bounds.min.x,
                              c & 2 ? bounds.max.y : bounds.min.y,
                              c & 4 ? bounds.max.z : bounds.min.z};
            corners.push_back(glm::vec3(world_from_object * glm::vec4(p, 1.0f)));
        }
    }
    return corners;
}

// The depth pass of one light: every object, whole and with its own cull mode, through the
// frame's rasterizer into a 1-sample depth plane seen from the light.
template <class Rasterizer>
ShadowMap draw_shadow_map(Rasterizer& rasterizer, const Scene& scene, const SceneAssets& assets,
                          const ShadowCamera& camera, const ReferenceHooks& hooks) {
    // A frame of its own whose only output is each texel's depth.
    std::vector<float> depths;
    raster::FrameOutputs outputs;
    outputs.depths = &depths;
    raster::DrawStats stats; // the frame's counts leave the pass out
    rasterizer.begin_frame({camera.size, camera.size, 1}, outputs);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const glm::mat4 world_from_object =
            world_from_object_of(scene.objects[i], assets.objects[i], hooks);
        rasterizer.draw(*assets.objects[i].mesh,
                        DepthShader{camera.clip_from_world * world_from_object},
                        draw_settings_of(scene.objects[i], world_from_object, i), stats);
    }
    rasterizer.end_frame(stats);
    return ShadowMap(camera, std::move(depths));
}

// A shadow map for each directional light with `shadows = true`, its pointer set in `lights`.
// The maps are owned by the returned vector (pointers stay valid: one allocation each).
template <class Rasterizer>
std::vector<std::unique_ptr<ShadowMap>>
draw_shadow_maps(Rasterizer& rasterizer, const Scene& scene, const SceneAssets& assets,
                 const ReferenceHooks& hooks, LightUniforms& lights) {
    std::vector<std::unique_ptr<ShadowMap>> maps;
    std::vector<glm::vec3> corners;
    std::size_t directional = 0; // index into lights.directional (scene order)
    for (const Light& light : scene.lights) {
        if (light.type != LightType::directional) continue;
        DirectionalLightUniform& uniform = lights.directional[directional++];
        if (!light.shadows) continue;
        if (corners.empty()) corners = caster_corners(scene, assets, hooks);
        const std::optional<ShadowCamera> camera =
            fit_shadow_camera(light.direction, corners, light.shadow_map_size);
        if (!camera) continue; // nothing casts: the light stays unshadowed
        maps.push_back(std::make_unique<ShadowMap>(
            draw_shadow_map(rasterizer, scene, assets, *camera, hooks)));
        uniform.shadow = maps.back().get();
    }
    return maps;
}

template <class Rasterizer>
void draw_objects(Rasterizer& rasterizer, const ShaderRegistry& shaders, const Scene& scene,
                  const SceneAssets& assets, const RenderSettings& settings,
                  const raster::FrameOutputs& outputs, raster::DrawStats& stats) {
    const ReferenceHooks& hooks = settings.reference_hooks;
    const raster::FrameSpec spec = frame_spec_of(scene, outputs);
    const float aspect = float(spec.width) / float(spec.height);
    const glm::mat4 clip_from_world = scene.camera.clip_from_world(aspect);
    LightUniforms lights = light_uniforms(scene.lights);
    const glm::vec3 camera_position = scene.camera.position;

    // The shadow pass, before any object is shaded (the normals view lights nothing).
    Stopwatch shadow_timer;
    const std::vector<std::unique_ptr<ShadowMap>> shadow_maps =
        settings.shading == ShadingOverride::none
            ? draw_shadow_maps(rasterizer, scene, assets, hooks, lights)
            : std::vector<std::unique_ptr<ShadowMap>>{};
    if (!shadow_maps.empty()) stats.ms_shadow += shadow_timer.lap_ms();

    rasterizer.begin_frame(spec, outputs);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        const ObjectAssets& loaded = assets.objects[i];
        const Mesh& mesh = *loaded.mesh;
        ObjectDraw d;
        d.world_from_object = world_from_object_of(object, loaded, hooks);
        d.clip_from_object = clip_from_world * d.world_from_object;
        d.normal_matrix = normal_matrix_of(d.world_from_object);
        d.camera_position = camera_position;
        d.settings = draw_settings_of(object, d.world_from_object, i);

        // One draw per material range, in order (a mesh without ranges is one default draw).
        if (mesh.material_ranges.empty()) {
            draw_range(rasterizer, shaders, mesh, loaded.materials.fallback, lights, d,
                       settings.shading, object, i, stats);
            continue;
        }
        for (const MaterialRange& range : mesh.material_ranges) {
            d.settings.first_triangle = range.first_triangle;
            d.settings.triangle_count = range.triangle_count;
            draw_range(rasterizer, shaders, mesh, loaded.materials.of(range.material), lights, d,
                       settings.shading, object, i, stats);
        }
    }
    rasterizer.end_frame(stats);
}

} // namespace

glm::mat4 world_from_object_of(const SceneObject& object, const ObjectAssets& loaded,
                               const ReferenceHooks& hooks) {
    if (!hooks.rotation_matrix) return world_from_object_of(object, loaded);
    return object.transform.world_from_object_with(
               hooks.rotation_matrix(object.transform.orientation)) *
           loaded.object_from_mesh;
}

raster::DrawSettings draw_settings_of(const SceneObject& object, const glm::mat4& world_from_object,
                                      std::size_t index) {
    raster::DrawSettings settings;
    settings.cull = face_cull_of(object.cull);
    settings.mirrored = glm::determinant(glm::mat3(world_from_object)) < 0;
    settings.object_id = std::uint32_t(index + 1);
    return settings;
}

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

int default_thread_count() {
    const int cpus = tbb::this_task_arena::max_concurrency(); // the affinity mask's CPUs
    const std::optional<double> quota = cgroup_cpu_limit();
    if (!quota) return cpus;
    return std::clamp(int(std::ceil(*quota - 1e-9)), 1, cpus);
}

int rasterizer_thread_count(int requested) {
    return requested > 0 ? raster::TiledRasterizer(requested).threads() : default_thread_count();
}

Framebuffer make_framebuffer(const Scene& scene) {
    return Framebuffer(scene.image.width, scene.image.height, scene.image.samples);
}

raster::FrameSpec frame_spec_of(const Scene& scene, const raster::FrameOutputs& outputs) {
    const glm::vec4 background(scene.image.background, 1.0f);
    if (const Framebuffer* fb = outputs.framebuffer)
        return {fb->width(), fb->height(), fb->samples(), background};
    return {scene.image.width, scene.image.height, scene.image.samples, background};
}

raster::FrameOutputs frame_outputs_of(const Scene& scene, const FrameBuffers& buffers) {
    raster::FrameOutputs outputs;
    outputs.framebuffer = buffers.framebuffer;
    outputs.image = buffers.image;
    outputs.camera = &scene.camera;
    outputs.rgb8 = buffers.rgb8;
    outputs.exposure = scene.image.exposure;
    return outputs;
}

SceneRenderer::SceneRenderer(const RenderSettings& settings)
    : SceneRenderer(settings, ShaderRegistry()) {}

SceneRenderer::SceneRenderer(const RenderSettings& settings, const ShaderRegistry& shaders)
    : settings_(settings)
    , shaders_(std::make_unique<const ShaderRegistry>(shaders)) {
    if (settings_.threads <= 0) settings_.threads = default_thread_count();
    const ReferenceHooks& hooks = settings.reference_hooks;
    if (hooks.any() && settings.rasterizer != RasterizerKind::reference)
        throw std::invalid_argument("reference hooks need the reference rasterizer (the tiled "
                                    "rasterizer always runs brougham's own stages)");
    if (bool(hooks.raster.edge_function) != bool(hooks.raster.is_top_left))
        throw std::invalid_argument("the coverage hooks go together: set both edge_function and "
                                    "is_top_left, or neither");
    if (settings.rasterizer == RasterizerKind::tiled)
        tiled_ = std::make_unique<raster::TiledRasterizer>(settings_.threads);
    else
        reference_ = std::make_unique<raster::ReferenceRasterizer>(hooks.raster);
}

SceneRenderer::~SceneRenderer() = default;
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;

void SceneRenderer::render(const Scene& scene, const SceneAssets& assets,
                           const FrameBuffers& buffers, raster::DrawStats& stats,
                           ShadingOverride shading) {
    RenderSettings settings = settings_;
    settings.shading = shading;
    const raster::FrameOutputs outputs = frame_outputs_of(scene, buffers);
    with_chosen_rasterizer(*this, [&](auto& rasterizer) {
        draw_objects(rasterizer, *shaders_, scene, assets, settings, outputs, stats);
    });
}

void render_scene(const Scene& scene, const SceneAssets& assets, const RenderSettings& settings,
                  Framebuffer& fb, raster::DrawStats& stats) {
    SceneRenderer(settings).render(scene, assets, fb, stats);
}

void render_scene(const Scene& scene, const SceneAssets& assets, const RenderSettings& settings,
                  const ShaderRegistry& shaders, Framebuffer& fb, raster::DrawStats& stats) {
    SceneRenderer(settings, shaders).render(scene, assets, fb, stats);
}

} // namespace brougham
