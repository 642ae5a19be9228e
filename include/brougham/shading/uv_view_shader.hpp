#pragma once
// The `uv` view: texture coordinates as colour, (u − ⌊u⌋, v − ⌊v⌋, 0), interpolated
// perspective-correctly. The fractional part keeps repeating (tiled) uvs visible; a mesh without
// uvs reads (0, 0) (raster/vertex_stage.hpp), so it draws black.

#include <cmath>

#include <glm/mat4x4.hpp>

#include "brougham/raster/shader.hpp"

namespace brougham {

struct UvViewShader {
    struct Varyings {
        glm::vec2 uv;
    };
    glm::mat4 clip_from_object{1.0f};

    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f), {in.uv}};
    }
    glm::vec4 fragment(const raster::Fragment<Varyings>& f) const {
        const glm::vec2 uv = f.varyings.uv;
        return {uv.x - std::floor(uv.x), uv.y - std::floor(uv.y), 0.0f, 1.0f};
    }
};

} // namespace brougham
