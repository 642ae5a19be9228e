#pragma once
// Exercise 4: a Blinn-Phong shader of your own, from brougham's Lambert, drawn from a scene
// through a ShaderRegistry (README.md). Write its three functions in my_blinn_phong.cpp;
// checks.cpp holds the shader to brougham's BlinnPhongShader, and render.cpp registers it as
// "my-blinn-phong" for the exercise's scene.
//
// The members are given: Lambert's (include/brougham/shading/lambert_shader.hpp) plus what
// the highlight needs. Start from LambertShader's vertex() and fragment().

#include <optional>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "brougham/raster/shader.hpp"
#include "brougham/render/shader_registry.hpp"
#include "brougham/shading/lighting.hpp"
#include "brougham/shading/surface.hpp"
#include "brougham/shading/surface_varyings.hpp"

namespace student {

struct MyBlinnPhong {
    // Lambert's varyings: world position, world normal, uv, vertex colour.
    using Varyings = brougham::SurfaceVaryings;

    glm::mat4 clip_from_object{1.0f};
    glm::mat4 world_from_object{1.0f};
    glm::mat3 normal_matrix{1.0f};      // world_from_object's inverse transpose
    glm::vec3 camera_position{0, 0, 0}; // world space: where the eye is
    glm::vec3 albedo{0.8f, 0.8f, 0.8f}; // Kd
    glm::vec3 specular{0, 0, 0};        // Ks
    float shininess = 1.0f;             // Ns, the highlight's exponent
    brougham::LightUniforms lights{};
    brougham::SurfaceMaps maps{};

    // The uniforms from one draw's inputs (the registry calls this for each material range):
    // the matrices, the camera, the material's Kd, Ks and Ns, the lights and the maps.
    static MyBlinnPhong from(const brougham::ShaderInputs& in);

    brougham::raster::ShadedVertex<Varyings>
    vertex(const brougham::raster::VertexAttributes& in) const;

    // Lambert's colour plus, for each light with n·l > 0, Ks · max(0, n·h)^Ns · radiance with
    // h the unit half vector between the directions to the light and to the eye.
    std::optional<glm::vec4> fragment(const brougham::raster::Fragment<Varyings>& f) const;
};

static_assert(brougham::ShaderFromInputs<MyBlinnPhong>);

} // namespace student
