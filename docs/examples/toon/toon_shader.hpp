#pragma once
// A worked example for docs/write-your-own-shader.md: a toon (cel) shader written outside the
// library, using only the public shader interface, and ready for a ShaderRegistry: `from` makes
// it from a scene's material, `schema` declares the parameters a scene may give it. It is
// compiled and tested in CI by tests/shading_example_shader_test.cpp (on both rasterizers) and
// tests/shader_registry_test.cpp (drawn from a scene by name, with parameters).
//
// The look: Lambert's n·l cut into `bands` flat steps, plus a dark rim where the surface turns
// away from the viewer — the classic cartoon shading.

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "brougham/raster/shader.hpp"
#include "brougham/render/shader_registry.hpp"

namespace toon {

struct ToonShader {
    // 1. Varyings: the floats the rasterizer interpolates (perspective-correct) for us.
    struct Varyings {
        glm::vec3 normal; // world space
        glm::vec3 to_eye; // world space, from the surface to the camera
    };

    // 2. Uniforms: plain members, the same for every vertex and fragment of a draw.
    glm::mat4 clip_from_object{1.0f};
    glm::mat4 world_from_object{1.0f};
    glm::mat3 normal_matrix{1.0f}; // world_from_object's inverse transpose
    glm::vec3 camera_position{0, 0, 5};
    glm::vec3 to_light{0, 1, 0}; // unit, world space
    glm::vec3 color{0.9f, 0.4f, 0.2f};
    int bands = 3;
    float rim = 0.25f; // |n·v| below this is outline-dark

    // 3. vertex(): object-space attributes in, clip position and varyings out.
    brougham::raster::ShadedVertex<Varyings>
    vertex(const brougham::raster::VertexAttributes& in) const {
        const glm::vec4 world = world_from_object * glm::vec4(in.position, 1.0f);
        return {clip_from_object * glm::vec4(in.position, 1.0f),
                {normal_matrix * in.normal, camera_position - glm::vec3(world)}};
    }

    // 4. fragment(): the interpolated varyings in, linear RGBA out.
    glm::vec4 fragment(const brougham::raster::Fragment<Varyings>& f) const {
        const glm::vec3 n = glm::normalize(f.varyings.normal);
        const glm::vec3 v = glm::normalize(f.varyings.to_eye);
        if (std::abs(glm::dot(n, v)) < rim) return {0.02f, 0.02f, 0.02f, 1.0f};
        const float diffuse = std::max(0.0f, glm::dot(n, to_light));
        // Round up to the next band, so a lit surface is never black.
        const float level = std::ceil(diffuse * float(bands)) / float(bands);
        return {color * std::max(level, 1.0f / float(bands)), 1.0f};
    }

    // 5. The parameters a scene's material may give: material = { shading = "toon", bands = 4 }.
    static brougham::ShaderSchema schema() {
        return {{brougham::ShaderParameter::integer("bands", 3, 1, 16),
                 brougham::ShaderParameter::number("rim", 0.25f, 0.0, 1.0)}};
    }

    // 6. The uniforms from one draw's inputs: what ShaderRegistry::add<ToonShader> calls for
    // each material range it draws. The light is the scene's first directional one.
    static ToonShader from(const brougham::ShaderInputs& in) {
        ToonShader s;
        s.clip_from_object = in.clip_from_object;
        s.world_from_object = in.world_from_object;
        s.normal_matrix = in.normal_matrix;
        s.camera_position = in.camera_position;
        if (!in.lights.directional.empty()) s.to_light = in.lights.directional.front().to_light;
        s.color = in.material.diffuse;
        s.bands = in.parameters.integer("bands");
        s.rim = in.parameters.number("rim");
        return s;
    }
};

// The compiler checks the contract: a ToonShader can be handed to either rasterizer, and to
// ShaderRegistry::add<ToonShader>(name, schema).
static_assert(brougham::raster::Shader<ToonShader>);
static_assert(brougham::ShaderFromInputs<ToonShader>);

} // namespace toon
