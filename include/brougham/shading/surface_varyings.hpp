#pragma once
// The varyings the built-in shaders share, and the vertex function that fills them.

#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "brougham/raster/shader.hpp"

namespace brougham {

struct SurfaceVaryings {
    glm::vec3 world_position;
    glm::vec3 normal; // world space, not unit length
    glm::vec2 uv;
    glm::vec3 color; // the vertex colour (white when the mesh has none)
};
// Float index of each member in SurfaceVaryings: the first float of its component in
// Fragment::gradient, FragmentSpan::varyings and a raster::VaryingMask.
inline constexpr int surface_world_position_component =
    int(offsetof(SurfaceVaryings, world_position) / sizeof(float));
inline constexpr int surface_normal_component =
    int(offsetof(SurfaceVaryings, normal) / sizeof(float));
inline constexpr int surface_uv_component = int(offsetof(SurfaceVaryings, uv) / sizeof(float));
inline constexpr int surface_color_component =
    int(offsetof(SurfaceVaryings, color) / sizeof(float));

// The components `floats` floats long from float index `first`, as a raster::VaryingMask.
constexpr raster::VaryingMask varying_components(int first, int floats) {
    return ((raster::VaryingMask(1) << floats) - 1) << first;
}
// SurfaceVaryings' members as masks, for the shaders' varyings_read().
inline constexpr raster::VaryingMask surface_world_position_read =
    varying_components(surface_world_position_component, 3);
inline constexpr raster::VaryingMask surface_normal_read =
    varying_components(surface_normal_component, 3);
inline constexpr raster::VaryingMask surface_uv_read = varying_components(surface_uv_component, 2);
inline constexpr raster::VaryingMask surface_color_read =
    varying_components(surface_color_component, 3);

inline raster::ShadedVertex<SurfaceVaryings>
shade_surface_vertex(const raster::VertexAttributes& in, const glm::mat4& clip_from_object,
                     const glm::mat4& world_from_object, const glm::mat3& normal_matrix) {
    const glm::vec4 p(in.position, 1.0f);
    return {clip_from_object * p,
            {glm::vec3(world_from_object * p), normal_matrix * in.normal, in.uv, in.color}};
}

// The unit normal facing the viewer's side: a back face (drawn when culling is off) is lit as
// seen from its own side. A zero normal stays zero.
inline glm::vec3 facing_normal(const glm::vec3& normal, bool front_facing) {
    const float length = glm::length(normal);
    const glm::vec3 n = length > 0 ? normal / length : glm::vec3(0);
    return front_facing ? n : -n;
}

} // namespace brougham
