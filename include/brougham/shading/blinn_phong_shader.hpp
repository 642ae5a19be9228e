#pragma once
// Blinn-Phong: Lambert's diffuse term plus a specular lobe per light,
//
//   colour = ambient_reflectance · ambient
//          + Σ_lights radiance · ( albedo · max(0, n·l) + Ks · max(0, n·h)^Ns · [n·l > 0] )
//
// with h = normalize(l + v), v the unit vector from the surface to the camera, all in world
// space and linear RGB (no 1/π, no energy normalization: the classic model MTL files assume).
// The specular term is not textured. Surface maps and alpha test as in surface.hpp. The power
// is portable::pow (math/portable_math.hpp), so the highlight has the same bits on every CPU.

#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "brougham/math/portable_math.hpp"
#include "brougham/raster/shader.hpp"
#include "brougham/shading/lighting.hpp"
#include "brougham/shading/surface.hpp"
#include "brougham/shading/surface_varyings.hpp"

namespace brougham {

struct BlinnPhongShader {
    using Varyings = SurfaceVaryings;
    glm::mat4 clip_from_object{1.0f};
    glm::mat4 world_from_object{1.0f};
    glm::mat3 normal_matrix{1.0f};
    glm::vec3 camera_position{0, 0, 0}; // world space
    glm::vec3 albedo{0.8f, 0.8f, 0.8f}; // Kd
    glm::vec3 specular{0, 0, 0};        // Ks
    float shininess = 1.0f;             // Ns (the exponent)
    LightUniforms lights{};
    SurfaceMaps maps{};

    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return shade_surface_vertex(in, clip_from_object, world_from_object, normal_matrix);
    }
    bool discards() const { return maps.alpha_tested(); } // the cut-out of surface.hpp
    raster::VaryingMask varyings_read() const {           // the view vector needs the position
        return surface_world_position_read | surface_normal_read | surface_color_read |
               (maps.samples_uv() ? surface_uv_read : 0);
    }
    std::optional<glm::vec4> fragment(const raster::Fragment<Varyings>& f) const {
        const Varyings& v = f.varyings;
        const std::optional<SurfaceColor> surface =
            shade_surface(maps, albedo, v.color, f, v.uv, surface_uv_component);
        if (!surface) return std::nullopt;
        const glm::vec3 n = facing_normal(v.normal, f.front_facing);
        const glm::vec3 to_eye = facing_normal(camera_position - v.world_position, true);
        glm::vec3 color = surface->ambient_reflectance * lights.ambient;
        for_each_light(lights, v.world_position, n, [&](const IncidentLight& light) {
            const float n_dot_l = glm::dot(n, light.to_light);
            if (!(n_dot_l > 0.0f)) return;
            const glm::vec3 h = facing_normal(light.to_light + to_eye, true);
            const float n_dot_h = std::max(0.0f, glm::dot(n, h));
            const float highlight = n_dot_h > 0.0f ? portable::pow(n_dot_h, shininess) : 0.0f;
            color += light.radiance * (surface->albedo * n_dot_l + specular * highlight);
        });
        return glm::vec4(color, 1.0f);
    }
};

} // namespace brougham
