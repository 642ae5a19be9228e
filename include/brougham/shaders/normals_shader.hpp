#pragma once
// Normals: the unit world-space normal as colour, (n + 1) / 2 — a debug view and a material.

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "brougham/raster/shader.hpp"

namespace brougham {

struct NormalsShader {
    struct Varyings {
        glm::vec3 normal; // world space, not unit length
    };
    glm::mat4 clip_from_object{1.0f};
    glm::mat3 normal_matrix{1.0f};

    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f), {normal_matrix * in.normal}};
    }
    glm::vec4 fragment(const raster::Fragment<Varyings>& f) const {
        const float length = glm::length(f.varyings.normal);
        glm::vec3 n = length > 0 ? f.varyings.normal / length : glm::vec3(0);
        if (!f.front_facing) n = -n;
        return {0.5f * n + 0.5f, 1.0f};
    }
};

} // namespace brougham
