#pragma once
// What every built-in shader does with a material's maps at one fragment: the surface colour
// (Kd · vertex colour · colour texture), its ambient reflectance, and the alpha-test cut-out.
//
//   albedo  = Kd · vertex colour · map_Kd(uv).rgb          (map_Kd sRGB-decoded at load)
//   ambient = Ka · vertex colour · map_Kd(uv).rgb, or the albedo when the material has no Ka
//   alpha   = d · map_Kd(uv).a · map_d(uv)                 (map_d: its alpha, else its red)
//   alpha < alpha_cutoff (0.5) → the fragment is discarded (a cut-out, not blending)
// Textures are sampled trilinearly with the level from the analytic screen-space derivatives
// of uv (Fragment::gradient), so both rasterizers pick the same level. Without textures and
// with d = 1 nothing is sampled and nothing is discarded.

#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "brougham/assets/material.hpp"
#include "brougham/assets/texture.hpp"
#include "brougham/raster/shader.hpp"

namespace brougham {

inline constexpr float alpha_cutoff = 0.5f;

// A material's maps and the values only they need. Texture pointers are non-owning (the
// resolved material, see material.hpp, owns them) and may be null.
struct SurfaceMaps {
    const Texture* color_texture = nullptr; // map_Kd or the scene's material.texture
    const Texture* alpha_texture = nullptr; // map_d
    WrapMode wrap = WrapMode::repeat;
    float dissolve = 1.0f;                          // d
    std::optional<glm::vec3> ambient_reflectance{}; // Ka; unset: the albedo

    bool alpha_tested() const { return dissolve < 1.0f || alpha_texture || color_texture; }
    bool samples_uv() const { return color_texture || alpha_texture; } // reads uv and its gradient
};

// The shader's view of a resolved material's maps (non-owning pointers into `material`).
inline SurfaceMaps surface_maps(const ResolvedMaterial& material) {
    return {material.color_texture.get(), material.alpha_texture.get(), material.wrap,
            material.dissolve, material.ambient};
}

struct SurfaceColor {
    glm::vec3 albedo;
    glm::vec3 ambient_reflectance;
};

// The surface at fragment f; `uv_component` is the float index of the uv varying (u; v is the
// next one). std::nullopt when the alpha test discards it.
template <class V>
std::optional<SurfaceColor>
shade_surface(const SurfaceMaps& maps, const glm::vec3& kd, const glm::vec3& vertex_color,
              const raster::Fragment<V>& f, glm::vec2 uv, int uv_component) {
    glm::vec4 texel{1, 1, 1, 1};
    float alpha = maps.dissolve;
    if (maps.samples_uv()) {
        const glm::vec2 du = f.gradient(uv_component), dv = f.gradient(uv_component + 1);
        const glm::vec2 duv_dx{du.x, dv.x}, duv_dy{du.y, dv.y};
        if (maps.color_texture) {
            texel = maps.color_texture->sample_trilinear(uv, duv_dx, duv_dy, maps.wrap);
            alpha *= texel.a;
        }
        if (maps.alpha_texture)
            alpha *= maps.alpha_texture->sample_trilinear(uv, duv_dx, duv_dy, maps.wrap).a;
    }
    if (alpha < alpha_cutoff) return std::nullopt;
    const glm::vec3 surface = vertex_color * glm::vec3(texel);
    return SurfaceColor{kd * surface, maps.ambient_reflectance ? *maps.ambient_reflectance * surface
                                                               : kd * surface};
}

} // namespace brougham
