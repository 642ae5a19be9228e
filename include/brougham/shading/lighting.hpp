#pragma once
// Lights as the shaders see them, in world space and linear RGB.
//
// - directional: parallel light travelling along `direction`; radiance = colour · intensity.
// - point: light from `position` with inverse-square falloff; at distance d the radiance is
//   colour · intensity / d² (a point exactly at the light receives nothing).
// - ambient: colour · intensity from every direction, summed over the scene's ambient lights;
//   a surface reflects it by its ambient reflectance (the MTL's Ka, else its albedo). No
//   ambient unless the scene asks for one.
// Lambert's term is albedo · max(0, n·l) · radiance, with no 1/π: the classic model MTL files
// assume (tests/shading_lambert_test.cpp holds it to the analytic answer).
// A directional light with a shadow map (`shadows = true`) has its radiance scaled by the
// map's visibility at the point (shadow_map.hpp); other lights cost nothing for it.

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "brougham/shading/shadow_map.hpp"

namespace brougham {

struct DirectionalLightUniform {
    glm::vec3 to_light{0, 1, 0};       // unit vector toward the light (minus the travel direction)
    glm::vec3 radiance{1, 1, 1};       // colour · intensity
    const ShadowMap* shadow = nullptr; // not owned; null: unshadowed
};

struct PointLightUniform {
    glm::vec3 position{0, 0, 0};  // world space
    glm::vec3 intensity{1, 1, 1}; // colour · intensity: the radiance at distance 1
};

struct LightUniforms {
    glm::vec3 ambient{0, 0, 0}; // summed ambient radiance
    std::vector<DirectionalLightUniform> directional;
    std::vector<PointLightUniform> point;

    bool any_shadowed() const {
        for (const DirectionalLightUniform& l : directional)
            if (l.shadow) return true;
        return false;
    }
    // Whether for_each_light reads the world position (point lights and shadow maps do).
    bool reads_world_position() const { return !point.empty() || any_shadowed(); }
};

// The light arriving at a world-space point from one light: unit direction toward it and its
// radiance there.
struct IncidentLight {
    glm::vec3 to_light;
    glm::vec3 radiance;
};

// Calls f(IncidentLight) for every directional and point light at `world_position`, in a fixed
// order (directional lights first, each kind in scene order). `normal` (unit, world space, the
// side being lit) sets a shadow map's slope-scaled bias; a shadowed light's radiance is scaled
// by its visibility there, and a light wholly shadowed at the point is skipped.
template <class F>
void for_each_light(const LightUniforms& lights, const glm::vec3& world_position,
                    const glm::vec3& normal, F&& f) {
    for (const DirectionalLightUniform& l : lights.directional) {
        if (!l.shadow) {
            f(IncidentLight{l.to_light, l.radiance});
            continue;
        }
        const float visibility = l.shadow->visibility(world_position, glm::dot(normal, l.to_light));
        if (visibility > 0) f(IncidentLight{l.to_light, l.radiance * visibility});
    }
    for (const PointLightUniform& l : lights.point) {
        const glm::vec3 offset = l.position - world_position;
        const float d2 = glm::dot(offset, offset);
        if (!(d2 > 0.0f)) continue;
        f(IncidentLight{offset / std::sqrt(d2), l.intensity / d2});
    }
}

} // namespace brougham
