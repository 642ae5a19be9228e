#pragma once
// Lambert: ambient_reflectance · ambient + albedo · Σ max(0, n·l) · radiance, in linear RGB
// (no 1/π). albedo = Kd · vertex colour · colour texture (see surface.hpp for the maps and the
// alpha test). Normals are interpolated in world space and renormalized per fragment; a back
// face (drawn when culling is off) is lit as seen from its own side.

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "brougham/lighting.hpp"
#include "brougham/raster/shader.hpp"
#include "brougham/shaders/lit_varyings.hpp"
#include "brougham/shaders/surface.hpp"

namespace brougham {

struct LambertShader {
    using Varyings = SurfaceVaryings;
    glm::mat4 clip_from_object{1.0f};
    glm::mat3 normal_matrix{1.0f};      // world_from_object's inverse transpose
    glm::vec3 albedo{0.8f, 0.8f, 0.8f}; // Kd, linear
    LightUniforms lights{};             // ambient, directional and point lights
    glm::mat4 world_from_object{1.0f};  // for point lights
    SurfaceMaps maps{};

    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return shade_surface_vertex(in, clip_from_object, world_from_object, normal_matrix);
    }
    std::optional<glm::vec4> fragment(const raster::Fragment<Varyings>& f) const {
        const Varyings& v = f.varyings;
        const std::optional<SurfaceColor> surface =
            shade_surface(maps, albedo, v.color, f, v.uv, surface_uv_component);
        if (!surface) return std::nullopt;
        const glm::vec3 n = facing_normal(v.normal, f.front_facing);
        // Light reaching the surface, ambient included when the albedo reflects it (no Ka).
        glm::vec3 light = maps.ambient_reflectance ? glm::vec3(0) : lights.ambient;
        for_each_light(lights, v.world_position, n, [&](const IncidentLight& l) {
            light += std::max(0.0f, glm::dot(n, l.to_light)) * l.radiance;
        });
        glm::vec3 color = surface->albedo * light;
        if (maps.ambient_reflectance) color += surface->ambient_reflectance * lights.ambient;
        return glm::vec4(color, 1.0f);
    }
};

} // namespace brougham
