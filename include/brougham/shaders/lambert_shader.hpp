#pragma once
// Lambert: albedo · (ambient + Σ max(0, n·l) · intensity · colour), in linear RGB (no 1/π).
// Normals are interpolated in world space and renormalized per fragment; a back face (drawn
// when culling is off) is lit as seen from its own side.

#include <algorithm>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "brougham/raster/shader.hpp"

namespace brougham {

// A light as the shaders see it: radiance = colour · intensity.
struct DirectionalLightUniform {
    glm::vec3 to_light{0, 1, 0}; // unit vector toward the light (minus the travel direction)
    glm::vec3 radiance{1, 1, 1};
};

struct LambertShader {
    struct Varyings {
        glm::vec3 normal; // world space, not unit length
        glm::vec3 color;
    };
    glm::mat4 clip_from_object{1.0f};
    glm::mat3 normal_matrix{1.0f}; // world_from_object's inverse transpose
    glm::vec3 albedo{0.8f, 0.8f, 0.8f};
    glm::vec3 ambient{0, 0, 0}; // radiance of ambient light
    std::vector<DirectionalLightUniform> lights;

    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f),
                {normal_matrix * in.normal, in.color}};
    }
    glm::vec4 fragment(const raster::Fragment<Varyings>& f) const {
        const float length = glm::length(f.varyings.normal);
        glm::vec3 n = length > 0 ? f.varyings.normal / length : glm::vec3(0);
        if (!f.front_facing) n = -n;
        glm::vec3 light = ambient;
        for (const DirectionalLightUniform& l : lights)
            light += std::max(0.0f, glm::dot(n, l.to_light)) * l.radiance;
        return {albedo * f.varyings.color * light, 1.0f};
    }
};

} // namespace brougham
