// Exercise 4 with brougham's own shader standing in (the instructor's build,
// -DBROUGHAM_EXERCISE_SOLUTIONS=ON): every check passes.
#include "my_blinn_phong.hpp"

#include "brougham/shading/blinn_phong_shader.hpp"

namespace student {

namespace {

brougham::BlinnPhongShader broughams(const MyBlinnPhong& s) {
    return {s.clip_from_object,
            s.world_from_object,
            s.normal_matrix,
            s.camera_position,
            s.albedo,
            s.specular,
            s.shininess,
            s.lights,
            s.maps};
}

} // namespace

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
    return brougham::shade_surface_vertex(in, clip_from_object, world_from_object, normal_matrix);
}

std::optional<glm::vec4>
MyBlinnPhong::fragment(const brougham::raster::Fragment<Varyings>& f) const {
    return broughams(*this).fragment(f);
}

} // namespace student
