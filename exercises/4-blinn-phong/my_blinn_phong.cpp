// Exercise 4: write MyBlinnPhong's from, vertex and fragment (see README.md for the maths and
// the trap). Start from brougham's LambertShader (include/brougham/shading/lambert_shader.hpp).
#include "my_blinn_phong.hpp"

#include "not_implemented.hpp"

namespace student {

MyBlinnPhong MyBlinnPhong::from(const brougham::ShaderInputs& in) {
    (void)in;
    throw exercise::not_implemented("student::MyBlinnPhong::from");
}

brougham::raster::ShadedVertex<MyBlinnPhong::Varyings>
MyBlinnPhong::vertex(const brougham::raster::VertexAttributes& in) const {
    (void)in;
    throw exercise::not_implemented("student::MyBlinnPhong::vertex");
}

std::optional<glm::vec4>
MyBlinnPhong::fragment(const brougham::raster::Fragment<Varyings>& f) const {
    (void)f;
    throw exercise::not_implemented("student::MyBlinnPhong::fragment");
}

} // namespace student
