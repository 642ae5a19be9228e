#pragma once
// Exercise 3's surface: a checkerboard computed from the texture coordinates at each pixel,
// one square per unit of u and v, unlit. No texture and no mip level: each pixel shows the
// square its interpolated (u, v) falls in, so the interpolation alone decides the picture.
// render.cpp adds it to the registry as "checker".

#include <cmath>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "brougham/raster/shader.hpp"
#include "brougham/render/shader_registry.hpp"

namespace exercise {

struct CheckerShader {
    struct Varyings {
        glm::vec2 uv;
    };
    glm::mat4 clip_from_object{1.0f};
    glm::vec3 light{0.9f, 0.9f, 0.9f}, dark{0.08f, 0.08f, 0.08f};

    brougham::raster::ShadedVertex<Varyings>
    vertex(const brougham::raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f), {in.uv}};
    }
    glm::vec4 fragment(const brougham::raster::Fragment<Varyings>& f) const {
        const long squares = std::lround(std::floor(f.varyings.uv.x) + std::floor(f.varyings.uv.y));
        return {squares % 2 == 0 ? light : dark, 1.0f};
    }
    static CheckerShader from(const brougham::ShaderInputs& in) {
        return {in.clip_from_object, in.material.diffuse, in.parameters.color("dark")};
    }
    static brougham::ShaderSchema schema() {
        return {{brougham::ShaderParameter::color("dark", {0.08f, 0.08f, 0.08f})}};
    }
};

} // namespace exercise
