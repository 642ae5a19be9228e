#pragma once
// Depth only: the shadow pass's shader (shadow_map.hpp). No varyings, nothing to shade; the
// rasterizer's depth test keeps the nearest caster per texel. The colour it writes is black
// and unused. Alpha cut-outs are not applied: every triangle casts.

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "brougham/raster/shader.hpp"

namespace brougham {

struct DepthShader {
    struct Varyings {};
    glm::mat4 clip_from_object{1.0f}; // the light's clip_from_world · world_from_object

    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f), {}};
    }
    glm::vec4 fragment(const raster::Fragment<Varyings>&) const { return {0, 0, 0, 1}; }
};

} // namespace brougham
