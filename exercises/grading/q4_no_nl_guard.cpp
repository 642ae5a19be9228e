// A wrong answer to exercise 4: the highlight added for every light, even one behind the
// surface (no [n·l > 0] factor), so a light below the horizon still glints.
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
        const float diffuse = std::max(0.0f, glm::dot(n, l.to_light));
        const glm::vec3 h = glm::normalize(l.to_light + to_eye);
        const float highlight = std::pow(std::max(0.0f, glm::dot(n, h)), shininess);
        color += l.radiance * (surface->albedo * diffuse + specular * highlight);
    });
    return glm::vec4(color, 1.0f);
}

} // namespace student
