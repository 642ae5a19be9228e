#pragma once
// The vertex stage's output: a clip-space position and N float varyings.
//
// Varyings travel as a plain float array so clipping and setup treat them uniformly; shaders
// see them as their own typed struct (see raster/shader.hpp).

#include <array>

#include <glm/vec4.hpp>

namespace brougham::raster {

template <int N>
struct ClipVertex {
    glm::vec4 position{0, 0, 0, 1}; // OpenGL clip space: visible when −w ≤ x, y, z ≤ w
    std::array<float, N> varyings{};
};

} // namespace brougham::raster
