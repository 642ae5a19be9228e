#include "brougham/render/empty_frame.hpp"

#include <array>

#include <glm/vec4.hpp>

#include "brougham/assets/mesh_bounds.hpp"
#include "brougham/render/scene_renderer.hpp"

namespace brougham {

namespace {

// The eight corners of an object's mesh bounds in world space.
std::array<glm::vec3, 8> world_corners(const SceneObject& object, const ObjectAssets& loaded,
                                       const MeshBounds& bounds) {
    const glm::mat4 world_from_object = world_from_object_of(object, loaded);
    std::array<glm::vec3, 8> corners;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 p{(i & 1) ? bounds.max.x : bounds.min.x,
                          (i & 2) ? bounds.max.y : bounds.min.y,
                          (i & 4) ? bounds.max.z : bounds.min.z};
        corners[std::size_t(i)] = glm::vec3(world_from_object * glm::vec4(p, 1.0f));
    }
    return corners;
}

std::string object_name(const Scene& scene, std::size_t i) {
    return "object." + std::to_string(i) + " (" + scene.objects[i].mesh.filename().string() + ")";
}

} // namespace

std::string empty_frame_cause(const Scene& posed, const SceneAssets& assets,
                              const raster::DrawStats& s) {
    if (s.triangles_in == 0) return "no object has a triangle";
    const glm::mat4 camera_from_world = posed.camera.camera_from_world();
    bool all_behind = true;
    for (std::size_t i = 0; i < posed.objects.size(); ++i) {
        const MeshBounds bounds = mesh_bounds(*assets.objects[i].mesh);
        if (bounds.empty) continue;
        const std::array<glm::vec3, 8> corners =
            world_corners(posed.objects[i], assets.objects[i], bounds);
        glm::vec3 lo = corners[0], hi = corners[0];
        for (const glm::vec3& c : corners) {
            lo = glm::min(lo, c), hi = glm::max(hi, c);
            // In front means camera-space z < −near (the camera looks down −Z).
            if ((camera_from_world * glm::vec4(c, 1.0f)).z < -posed.camera.near) all_behind = false;
        }
        const glm::vec3 eye = posed.camera.position;
        if (glm::all(glm::greaterThanEqual(eye, lo)) && glm::all(glm::lessThanEqual(eye, hi)))
            return "the camera is inside the bounds of " + object_name(posed, i) +
                   ", so every triangle faces away from it";
    }
    if (all_behind) return "everything is behind the camera, or nearer than camera.near";
    const std::uint64_t dropped = s.degenerate + s.nonfinite;
    if (s.culled > 0 && s.culled + dropped + s.rejected == s.triangles_in && s.rejected == 0)
        return "every triangle was culled as facing away (a reversed winding or a mirroring "
               "scale; cull = \"none\" draws both sides)";
    return "everything is outside the camera's view";
}

} // namespace brougham
