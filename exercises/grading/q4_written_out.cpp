// A right answer to exercise 4 written otherwise than brougham's: glm::normalize for the unit
// vectors, the half vector summed and normalized in place, pow of the clamped cosine.
#include <algorithm>
#include <cmath>

#include "q4_from_and_vertex.hpp"

namespace student {

std::optional<glm::vec4>
MyBlinnPhong::fragment(const brougham::raster::Fragment<Varyings>& f) const {
    const Varyings& v = f.varyings;
    const auto surface =
        brougham::shade_surface(maps, albedo, v.color, f, v.uv, brougham::surface_uv_component);
    if (!surface) return std::nullopt;
    const glm::vec3 n = unit_normal(v.normal, f.front_facing);
    const glm::vec3 to_eye = glm::normalize(camera_position - v.world_position);
    glm::vec3 color = surface->ambient_reflectance * lights.ambient;
    brougham::for_each_light(lights, v.world_position, n, [&](const brougham::IncidentLight& l) {
        const float diffuse = glm::dot(n, l.to_light);
        if (diffuse <= 0) return;
        const glm::vec3 h = glm::normalize(l.to_light + to_eye);
        const float highlight = std::pow(std::max(0.0f, glm::dot(n, h)), shininess);
        color += l.radiance * (surface->albedo * diffuse + specular * highlight);
    });
    return glm::vec4(color, 1.0f);
}

} // namespace student
