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
    // order, one lane per float — so each lane has fragment's bits. Materials with maps or a
    // cut-out, and shadowed lights, take `fragment` lane by lane.
    void fragment_span(const raster::FragmentSpan<Varyings>& s, raster::SpanColors& out) const {
        constexpr int W = raster::FragmentSpan<Varyings>::width;
        if (maps.alpha_tested() || lights.any_shadowed()) {
            raster::shade_lanes_one_by_one(*this, s, out);
            return;
        }
        const auto& v = s.varyings;
        // Float indices of world_position, normal and colour in Varyings (surface_varyings.hpp).
        constexpr int P = surface_world_position_component, Nrm = surface_normal_component,
                      C = surface_color_component;
        // facing_normal: normal / length(normal), zero stays zero, flipped for a back face.
        float nx[W], ny[W], nz[W];
        for (int i = 0; i < W; ++i) {
            const float x = v[Nrm][i], y = v[Nrm + 1][i], z = v[Nrm + 2][i];
            const float length = std::sqrt((x * x + y * y) + z * z);
            // Divided in every lane (0/0 is a quiet NaN, discarded) so the loop has no branch.
            const float ux = x / length, uy = y / length, uz = z / length;
            const bool nonzero = length > 0;
            nx[i] = nonzero ? ux : 0.0f;
            ny[i] = nonzero ? uy : 0.0f;
            nz[i] = nonzero ? uz : 0.0f;
        }
        if (!s.front_facing)
            for (int i = 0; i < W; ++i) nx[i] = -nx[i], ny[i] = -ny[i], nz[i] = -nz[i];

        const glm::vec3 start = maps.ambient_reflectance ? glm::vec3(0) : lights.ambient;
        float lr[W], lg[W], lb[W];
        for (int i = 0; i < W; ++i) lr[i] = start.r, lg[i] = start.g, lb[i] = start.b;
        for (const DirectionalLightUniform& l : lights.directional)
            for (int i = 0; i < W; ++i) {
                const float d =
                    (nx[i] * l.to_light.x + ny[i] * l.to_light.y) + nz[i] * l.to_light.z;
                const float m = 0.0f < d ? d : 0.0f; // std::max(0.0f, d)
                lr[i] += m * l.radiance.r, lg[i] += m * l.radiance.g, lb[i] += m * l.radiance.b;
            }
        for (const PointLightUniform& l : lights.point)
            for (int i = 0; i < W; ++i) {
                const float ox = l.position.x - v[P][i], oy = l.position.y - v[P + 1][i],
                            oz = l.position.z - v[P + 2][i];
                const float d2 = (ox * ox + oy * oy) + oz * oz;
                const float distance = std::sqrt(d2);
                const float d =
                    (nx[i] * (ox / distance) + ny[i] * (oy / distance)) + nz[i] * (oz / distance);
                const float m = 0.0f < d ? d : 0.0f;
                const float r = lr[i] + m * (l.intensity.r / d2),
                            g = lg[i] + m * (l.intensity.g / d2),
                            b = lb[i] + m * (l.intensity.b / d2);
                const bool lit = d2 > 0.0f; // a point at the light receives nothing
                lr[i] = lit ? r : lr[i];
                lg[i] = lit ? g : lg[i];
                lb[i] = lit ? b : lb[i];
            }
        // albedo = Kd · vertex colour (· a white texel, which changes no bit).
        for (int i = 0; i < W; ++i) {
            out.r[i] = (albedo.r * v[C][i]) * lr[i];
            out.g[i] = (albedo.g * v[C + 1][i]) * lg[i];
            out.b[i] = (albedo.b * v[C + 2][i]) * lb[i];
            out.a[i] = 1.0f;
        }
        if (maps.ambient_reflectance) {
            const glm::vec3 ka = *maps.ambient_reflectance, ambient = lights.ambient;
            for (int i = 0; i < W; ++i) {
                out.r[i] += (ka.r * v[C][i]) * ambient.r;
                out.g[i] += (ka.g * v[C + 1][i]) * ambient.g;
                out.b[i] += (ka.b * v[C + 2][i]) * ambient.b;
            }
        }
        out.kept = s.lanes;
    }
};

} // namespace brougham
