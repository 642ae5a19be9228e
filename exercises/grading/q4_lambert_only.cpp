// A wrong answer to exercise 4: Lambert's fragment as it is, without the highlight.
#include <algorithm>

#include "q4_from_and_vertex.hpp"

namespace student {

std::optional<glm::vec4>
MyBlinnPhong::fragment(const brougham::raster::Fragment<Varyings>& f) const {
    const Varyings& v = f.varyings;
    const auto surface =
        brougham::shade_surface(maps, albedo, v.color, f, v.uv, brougham::surface_uv_component);
    if (!surface) return std::nullopt;
    const glm::vec3 n = unit_normal(v.normal, f.front_facing);
    glm::vec3 color = surface->ambient_reflectance * lights.ambient;
    brougham::for_each_light(lights, v.world_position, n, [&](const brougham::IncidentLight& l) {
        color += l.radiance * surface->albedo * std::max(0.0f, glm::dot(n, l.to_light));
    });
    return glm::vec4(color, 1.0f);
}

} // namespace student
