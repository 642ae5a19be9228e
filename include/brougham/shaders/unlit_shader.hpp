#pragma once
// Unlit: the material colour times the vertex colour, no lighting.

#include <glm/mat4x4.hpp>

#include "brougham/raster/shader.hpp"

namespace brougham {

struct UnlitShader {
    struct Varyings {
        glm::vec3 color;
    };
    glm::mat4 clip_from_object{1.0f};
    glm::vec3 color{1, 1, 1}; // linear RGB

    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f), {in.color}};
    }
    glm::vec4 fragment(const raster::Fragment<Varyings>& f) const {
        return {color * f.varyings.color, 1.0f};
    }
};

} // namespace brougham
