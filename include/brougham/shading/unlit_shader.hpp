#pragma once
// Unlit: the material colour times the vertex colour (times the colour texture), no lighting.
// Maps and alpha test as in surface.hpp.

#include <cstddef>
#include <optional>

#include <glm/mat4x4.hpp>

#include "brougham/raster/shader.hpp"
#include "brougham/shading/surface.hpp"
#include "brougham/shading/surface_varyings.hpp"

namespace brougham {

struct UnlitShader {
    struct Varyings {
        glm::vec3 color;
        glm::vec2 uv;
    };
    // Float indices of the members in Varyings.
    static constexpr int color_component = int(offsetof(Varyings, color) / sizeof(float));
    static constexpr int uv_component = int(offsetof(Varyings, uv) / sizeof(float));
    glm::mat4 clip_from_object{1.0f};
    glm::vec3 color{1, 1, 1}; // linear RGB
    SurfaceMaps maps{};

    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f), {in.color, in.uv}};
    }
    bool discards() const { return maps.alpha_tested(); } // the cut-out of surface.hpp
    raster::VaryingMask varyings_read() const {
        return varying_components(color_component, 3) |
               (maps.samples_uv() ? varying_components(uv_component, 2) : 0);
    }
    std::optional<glm::vec4> fragment(const raster::Fragment<Varyings>& f) const {
        const std::optional<SurfaceColor> surface =
            shade_surface(maps, color, f.varyings.color, f, f.varyings.uv, uv_component);
        if (!surface) return std::nullopt;
        return glm::vec4(surface->albedo, 1.0f);
    }
};

} // namespace brougham
