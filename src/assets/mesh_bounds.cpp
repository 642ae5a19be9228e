#include "brougham/assets/mesh_bounds.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace brougham {

MeshBounds mesh_bounds(const Mesh& mesh) {
    MeshBounds bounds;
    if (mesh.indices.empty()) return bounds;
    // Same operations, in the same order, as llvmpipe_ref's mesh_bounds().
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (std::uint32_t v : mesh.indices) {
        lo = glm::min(lo, mesh.positions[v]);
        hi = glm::max(hi, mesh.positions[v]);
    }
    bounds.empty = false;
    bounds.min = lo;
    bounds.max = hi;
    bounds.center = 0.5f * (lo + hi);
    for (std::uint32_t v : mesh.indices)
        bounds.radius = std::max(bounds.radius, glm::length(mesh.positions[v] - bounds.center));
    return bounds;
}

glm::mat4 fit_matrix(const Mesh& mesh) {
    const MeshBounds bounds = mesh_bounds(mesh);
    if (bounds.empty) return glm::mat4(1.0f);
    if (!(bounds.radius > 0.0f) || !std::isfinite(bounds.radius))
        return glm::translate(glm::mat4(1.0f), -bounds.center);
    return glm::translate(glm::scale(glm::mat4(1.0f), glm::vec3(1.0f / bounds.radius)),
                          -bounds.center);
}

} // namespace brougham
