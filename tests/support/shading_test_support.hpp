#pragma once
// What the shading, texture and material tests share: meshes built in memory (a finely
// tessellated sphere with analytic normals, a uv quad) and an orthographic camera whose pixel
// centres map to known world points.

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "brougham/assets/mesh.hpp"

namespace brougham::shading_test {

// A unit sphere, `segments` around × `rings` from pole to pole, normals = positions (exact),
// uvs = (longitude, latitude) in [0, 1].
inline Mesh unit_sphere(int segments, int rings) {
    Mesh mesh;
    const double pi = 3.14159265358979323846;
    for (int r = 0; r <= rings; ++r) {
        const double theta = pi * r / rings; // from +y down
        for (int s = 0; s <= segments; ++s) {
            const double phi = 2 * pi * s / segments;
            const glm::vec3 p(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                              float(-std::sin(theta) * std::sin(phi)));
            mesh.positions.push_back(p);
            mesh.normals.push_back(p);
            mesh.uvs.emplace_back(float(s) / float(segments), 1.0f - float(r) / float(rings));
            mesh.position_ids.push_back(std::uint32_t(mesh.positions.size() - 1));
        }
    }
    const auto index = [&](int r, int s) { return std::uint32_t(r * (segments + 1) + s); };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            // Counter-clockwise seen from outside.
            mesh.indices.insert(mesh.indices.end(),
                                {index(r, s), index(r + 1, s), index(r + 1, s + 1)});
            mesh.indices.insert(mesh.indices.end(),
                                {index(r, s), index(r + 1, s + 1), index(r, s + 1)});
        }
    mesh.material_ranges.push_back({0, std::uint32_t(mesh.triangle_count()), -1});
    return mesh;
}

// The quad [-1, 1]² in the z = 0 plane facing +z, uv (0, 0) at (-1, -1) and (1, 1) at (1, 1)
// (times `uv_scale`), two triangles.
inline Mesh uv_quad(float uv_scale = 1.0f) {
    Mesh mesh;
    mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    mesh.uvs = {{0, 0}, {uv_scale, 0}, {uv_scale, uv_scale}, {0, uv_scale}};
    mesh.position_ids = {0, 1, 2, 3};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    mesh.material_ranges.push_back({0, 2, -1});
    return mesh;
}

// An orthographic view down −z of the square [-half, half]² (a square image): pixel (i, j) of
// an n×n image has its centre at world (x, y) = pixel_to_world(i, j, n, half).
inline glm::mat4 ortho_clip_from_world(float half) {
    return glm::ortho(-half, half, -half, half, 0.5f, 10.0f) *
           glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
}
inline glm::vec2 pixel_to_world(int i, int j, int n, float half) {
    return {-half + (float(i) + 0.5f) * 2 * half / float(n),
            half - (float(j) + 0.5f) * 2 * half / float(n)};
}

} // namespace brougham::shading_test
