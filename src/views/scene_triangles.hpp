#pragma once
// The triangles the rasterizers set up for a scene, for the views that draw geometry itself
// (wireframe, tiles): the same object matrices as render/scene_renderer.cpp, a position-only vertex
// stage, and the shared primitive stage (clip, snap, cull), so a view sees exactly the
// triangles that are rasterized.

#include "brougham/raster/primitive_stage.hpp"
#include "brougham/raster/vertex_stage.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"

namespace brougham::views {

// The clip position only: the views here need no varyings.
struct PositionShader {
    struct Varyings {};
    glm::mat4 clip_from_object{1.0f};
    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f), {}};
    }
    glm::vec4 fragment(const raster::Fragment<Varyings>&) const { return glm::vec4(1.0f); }
};

// Calls emit(const raster::SetupTriangle<0>&) for every triangle of every object that survives
// the primitive stage at width × height, objects in order, triangles in submission order.
template <class Emit>
void for_each_setup_triangle(const Scene& scene, const SceneAssets& assets, int width, int height,
                             Emit&& emit) {
    const glm::mat4 clip_from_world = scene.camera.clip_from_world(float(width) / float(height));
    const raster::Viewport viewport{width, height};
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Mesh& mesh = *assets.objects[i].mesh;
        const glm::mat4 world_from_object =
            world_from_object_of(scene.objects[i], assets.objects[i]);
        const PositionShader shader{clip_from_world * world_from_object};
        std::vector<raster::ClipVertexOf<PositionShader>> vertices(mesh.vertex_count());
        raster::run_vertex_stage(shader, mesh, 0, mesh.vertex_count(), vertices.data());
        const raster::DrawSettings settings =
            draw_settings_of(scene.objects[i], world_from_object, i);
        raster::DrawStats stats;
        raster::run_primitive_stage(vertices.data(), mesh.indices.data(), 0, mesh.triangle_count(),
                                    viewport, settings, raster::varyings_read_by(shader), stats,
                                    emit);
    }
}

} // namespace brougham::views
