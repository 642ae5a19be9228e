#pragma once
// MyBlinnPhong::from and vertex as the grading variants of exercise 4 share them: each variant
// differs in fragment() only. Included by exactly one source of each variant.
#include <glm/geometric.hpp>

#include "my_blinn_phong.hpp"

namespace student {

MyBlinnPhong MyBlinnPhong::from(const brougham::ShaderInputs& in) {
    MyBlinnPhong s;
    s.clip_from_object = in.clip_from_object;
    s.world_from_object = in.world_from_object;
    s.normal_matrix = in.normal_matrix;
    s.camera_position = in.camera_position;
    s.albedo = in.material.diffuse;
    s.specular = in.material.specular;
    s.shininess = in.material.shininess;
    s.lights = in.lights;
    s.maps = in.maps;
    return s;
}

brougham::raster::ShadedVertex<MyBlinnPhong::Varyings>
MyBlinnPhong::vertex(const brougham::raster::VertexAttributes& in) const {
    const glm::vec4 p(in.position, 1.0f);
    return {clip_from_object * p,
            {glm::vec3(world_from_object * p), normal_matrix * in.normal, in.uv, in.color}};
}

// The lit side's unit normal and the unit vector to the eye, as a student writes them.
inline glm::vec3 unit_normal(const glm::vec3& n, bool front_facing) {
    const glm::vec3 u = glm::normalize(n);
    return front_facing ? u : -u;
}

} // namespace student
