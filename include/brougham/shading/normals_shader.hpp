#pragma once
// Normals: the unit world-space normal as colour, (n + 1) / 2 — a debug view and a material.
// It keeps the material's cut-out (surface.hpp's alpha test) so holes stay holes, but ignores
// its colours.

#include <cstddef>
#include <optional>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "brougham/raster/shader.hpp"
#include "brougham/shading/surface.hpp"
#include "brougham/shading/surface_varyings.hpp"

namespace brougham {

struct NormalsShader {
    struct Varyings {
        glm::vec3 normal; // world space, not unit length
        glm::vec2 uv;
    };
    // Float indices of the members in Varyings.
    static constexpr int normal_component = int(offsetof(Varyings, normal) / sizeof(float));
    static constexpr int uv_component = int(offsetof(Varyings, uv) / sizeof(float));
    glm::mat4 clip_from_object{1.0f};
    glm::mat3 normal_matrix{1.0f};
    SurfaceMaps maps{};

    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f),
                {normal_matrix * in.normal, in.uv}};
    }
    bool discards() const { return maps.alpha_tested(); } // the cut-out of surface.hpp
    raster::VaryingMask varyings_read() const {
        return varying_components(normal_component, 3) |
               (maps.samples_uv() ? varying_components(uv_component, 2) : 0);
    }
    std::optional<glm::vec4> fragment(const raster::Fragment<Varyings>& f) const {
        if (maps.alpha_tested() &&
            !shade_surface(maps, glm::vec3(1), glm::vec3(1), f, f.varyings.uv, uv_component))
            return std::nullopt;
        return glm::vec4(0.5f * facing_normal(f.varyings.normal, f.front_facing) + 0.5f, 1.0f);
    }
};

} // namespace brougham
