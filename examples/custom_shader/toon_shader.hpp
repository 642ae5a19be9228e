#pragma once
// A toon (cel) shader written outside the library: Lambert's n·l cut into `bands` flat steps,
// and a dark rim where the surface turns away from the viewer (docs/write-your-own-shader.md).
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include <brougham/raster/shader.hpp>
#include <brougham/render/shader_registry.hpp>

struct ToonShader {
    struct Varyings {     // what the rasterizer interpolates, perspective-correct
        glm::vec3 normal; // world space
        glm::vec3 to_eye; // world space, from the surface point to the camera
    };
    glm::mat4 clip_from_object{1.0f}, world_from_object{1.0f}; // uniforms: fixed for a draw
    glm::mat3 normal_matrix{1.0f}; // world_from_object's inverse transpose
    glm::vec3 camera_position{0, 0, 5}, to_light{0, 1, 0}, color{0.9f, 0.4f, 0.2f};
    int bands = 3;
    float rim = 0.25f; // |n·v| below this is outline-dark
    static brougham::ShaderSchema schema() {
        return {{brougham::ShaderParameter::integer("bands", 3, 1, 16),
                 brougham::ShaderParameter::number("rim", 0.25f, 0.0, 1.0)}};
    }
    static ToonShader from(const brougham::ShaderInputs& in) { // the uniforms of one draw
        ToonShader s{in.clip_from_object, in.world_from_object, in.normal_matrix,
                     in.camera_position};
        if (!in.lights.directional.empty()) s.to_light = in.lights.directional.front().to_light;
        s.color = in.material.diffuse;
        s.bands = in.parameters.integer("bands");
        s.rim = in.parameters.number("rim");
        return s;
    }
    brougham::raster::ShadedVertex<Varyings>
    vertex(const brougham::raster::VertexAttributes& v) const {
        const glm::vec4 world = world_from_object * glm::vec4(v.position, 1.0f);
        return {clip_from_object * glm::vec4(v.position, 1.0f),
                {normal_matrix * v.normal, camera_position - glm::vec3(world)}};
    }
    glm::vec4 fragment(const brougham::raster::Fragment<Varyings>& f) const {
        const glm::vec3 n = glm::normalize(f.varyings.normal);
        const glm::vec3 v = glm::normalize(f.varyings.to_eye);
        if (std::abs(glm::dot(n, v)) < rim) return {0.02f, 0.02f, 0.02f, 1.0f};
        const float diffuse = std::max(0.0f, glm::dot(n, to_light));
        const float level = std::ceil(diffuse * float(bands)) / float(bands); // never black
        return {color * std::max(level, 1.0f / float(bands)), 1.0f};
    }
};
static_assert(brougham::ShaderFromInputs<ToonShader>); // hence raster::Shader<ToonShader>
