#pragma once
// Lambert: ambient_reflectance · ambient + albedo · Σ max(0, n·l) · radiance, in linear RGB
// (no 1/π). albedo = Kd · vertex colour · colour texture (see surface.hpp for the maps and the
// alpha test). Normals are interpolated in world space and renormalized per fragment; a back
// face (drawn when culling is off) is lit as seen from its own side.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "brougham/raster/shader.hpp"
#include "brougham/shading/lighting.hpp"
#include "brougham/shading/surface.hpp"
#include "brougham/shading/surface_varyings.hpp"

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
    bool discards() const { return maps.alpha_tested(); } // the cut-out of surface.hpp
    raster::VaryingMask varyings_read() const {
        return surface_normal_read | surface_color_read |
               (maps.samples_uv() ? surface_uv_read : 0) |
               (lights.reads_world_position() ? surface_world_position_read : 0);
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

    // The same shader on a span of fragments (raster::SpanShader): `fragment`'s operations, in its
    // order, on lanes (raster/float_lanes.hpp) — so each lane has fragment's bits. Materials with
    // maps or a cut-out, and shadowed lights, take `fragment` lane by lane.
    template <int W>
    void fragment_span(const raster::FragmentSpan<Varyings, W>& s,
                       raster::SpanColors<W>& out) const {
        using Lanes = raster::FloatLanes<W>;
        if (maps.alpha_tested() || lights.any_shadowed()) {
            raster::shade_lanes_one_by_one(*this, s, out);
            return;
        }
        const auto& v = s.varyings;
        // Float indices of world_position, normal and colour in Varyings (surface_varyings.hpp).
        constexpr int P = surface_world_position_component, Nrm = surface_normal_component,
                      C = surface_color_component;
        // facing_normal: normal / length(normal), zero stays zero, flipped for a back face.
        // Divided in every lane (0/0 is a quiet NaN, replaced) so there is no branch.
        const Lanes length =
            sqrt((v[Nrm] * v[Nrm] + v[Nrm + 1] * v[Nrm + 1]) + v[Nrm + 2] * v[Nrm + 2]);
        const raster::LaneMask<W> nonzero = length > 0.0f;
        Lanes nx = select(nonzero, v[Nrm] / length, 0.0f);
        Lanes ny = select(nonzero, v[Nrm + 1] / length, 0.0f);
        Lanes nz = select(nonzero, v[Nrm + 2] / length, 0.0f);
        if (!s.front_facing) nx = -nx, ny = -ny, nz = -nz;

        // Light reaching the surface, ambient included when the albedo reflects it (no Ka).
        const glm::vec3 start = maps.ambient_reflectance ? glm::vec3(0) : lights.ambient;
        Lanes lr = start.r, lg = start.g, lb = start.b;
        for (const DirectionalLightUniform& l : lights.directional) {
            const Lanes d = (nx * l.to_light.x + ny * l.to_light.y) + nz * l.to_light.z;
            const Lanes m = select(0.0f < d, d, 0.0f); // std::max(0.0f, d)
            lr += m * l.radiance.r, lg += m * l.radiance.g, lb += m * l.radiance.b;
        }
        for (const PointLightUniform& l : lights.point) {
            const Lanes ox = l.position.x - v[P], oy = l.position.y - v[P + 1],
                        oz = l.position.z - v[P + 2];
            const Lanes d2 = (ox * ox + oy * oy) + oz * oz;
            const Lanes distance = sqrt(d2);
            const Lanes d = (nx * (ox / distance) + ny * (oy / distance)) + nz * (oz / distance);
            const Lanes m = select(0.0f < d, d, 0.0f);
            const raster::LaneMask<W> lit = d2 > 0.0f; // a point at the light receives nothing
            lr = select(lit, lr + m * (l.intensity.r / d2), lr);
            lg = select(lit, lg + m * (l.intensity.g / d2), lg);
            lb = select(lit, lb + m * (l.intensity.b / d2), lb);
        }
        // albedo = Kd · vertex colour (· a white texel, which changes no bit).
        out.r = (albedo.r * v[C]) * lr;
        out.g = (albedo.g * v[C + 1]) * lg;
        out.b = (albedo.b * v[C + 2]) * lb;
        out.a = 1.0f;
        if (maps.ambient_reflectance) {
            const glm::vec3 ka = *maps.ambient_reflectance, ambient = lights.ambient;
            out.r += (ka.r * v[C]) * ambient.r;
            out.g += (ka.g * v[C + 1]) * ambient.g;
            out.b += (ka.b * v[C + 2]) * ambient.b;
        }
        out.kept = s.lanes;
    }
};

} // namespace brougham
