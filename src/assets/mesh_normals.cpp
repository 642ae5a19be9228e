#include "brougham/assets/mesh_normals.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>

#include "brougham/core/diagnostics.hpp"

namespace brougham {
namespace {

// Twice the triangle's area times its unit normal (counter-clockwise front).
glm::vec3 area_normal(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2) {
    return glm::cross(p1 - p0, p2 - p0);
}

// Unit length, or (0, 0, 0) when `n` is zero or not finite.
glm::vec3 unit_or_zero(const glm::vec3& n) {
    const float length = glm::length(n);
    if (!(length > 0.0f) || !std::isfinite(length)) return glm::vec3(0.0f);
    return n / length;
}

Mesh flat_normals(const Mesh& mesh) {
    const std::size_t corners = mesh.indices.size();
    Mesh out;
    out.path = mesh.path;
    out.materials = mesh.materials;
    out.material_ranges = mesh.material_ranges;
    out.positions.reserve(corners);
    out.normals.reserve(corners);
    out.indices.reserve(corners);
    const bool uvs = !mesh.uvs.empty(), colors = !mesh.colors.empty();
    const bool ids = !mesh.position_ids.empty();
    if (uvs) out.uvs.reserve(corners);
    if (colors) out.colors.reserve(corners);
    out.position_ids.reserve(corners);

    // Unshare: corner c of the input becomes vertex c of the output.
    for (std::size_t c = 0; c < corners; c += 3) {
        const std::uint32_t v[3] = {mesh.indices[c], mesh.indices[c + 1], mesh.indices[c + 2]};
        const glm::vec3 n = unit_or_zero(
            area_normal(mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]]));
        for (std::uint32_t k : v) {
            out.indices.push_back(static_cast<std::uint32_t>(out.positions.size()));
            out.positions.push_back(mesh.positions[k]);
            out.normals.push_back(n);
            if (uvs) out.uvs.push_back(mesh.uvs[k]);
            if (colors) out.colors.push_back(mesh.colors[k]);
            out.position_ids.push_back(ids ? mesh.position_ids[k] : k);
        }
    }
    return out;
}

Mesh smooth_normals(const Mesh& mesh) {
    const bool ids = mesh.position_ids.size() == mesh.positions.size();
    auto point_of = [&](std::uint32_t v) { return ids ? mesh.position_ids[v] : v; };
    std::uint32_t point_count = 0;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        point_count = std::max(point_count, point_of(static_cast<std::uint32_t>(v)) + 1);

    // Accumulate area-weighted face normals per point, triangles in order.
    std::vector<glm::vec3> sums(point_count, glm::vec3(0.0f));
    for (std::size_t c = 0; c + 2 < mesh.indices.size(); c += 3) {
        const std::uint32_t a = mesh.indices[c], b = mesh.indices[c + 1], d = mesh.indices[c + 2];
        const glm::vec3 n = area_normal(mesh.positions[a], mesh.positions[b], mesh.positions[d]);
        if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) continue;
        sums[point_of(a)] += n;
        sums[point_of(b)] += n;
        sums[point_of(d)] += n;
    }
    for (glm::vec3& s : sums) s = unit_or_zero(s);

    Mesh out = mesh;
    out.normals.resize(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        out.normals[v] = sums[point_of(static_cast<std::uint32_t>(v))];
    return out;
}

} // namespace

bool has_vertex_normals(const Mesh& mesh) {
    return !mesh.positions.empty() && mesh.normals.size() == mesh.positions.size();
}

NormalsMode resolve_normals_mode(const Mesh& mesh, NormalsMode mode) {
    if (mode != NormalsMode::automatic) return mode;
    return has_vertex_normals(mesh) ? NormalsMode::file : NormalsMode::flat;
}

Mesh with_normals(const Mesh& mesh, NormalsMode mode) {
    switch (resolve_normals_mode(mesh, mode)) {
    case NormalsMode::file:
        if (!has_vertex_normals(mesh) && !mesh.positions.empty())
            throw Error(FileLoc{mesh.path.string()},
                        "normals = \"file\", but the file has no normals for every face corner "
                        "(use \"auto\", \"flat\" or \"smooth\")");
        return mesh;
    case NormalsMode::flat:
        return flat_normals(mesh);
    case NormalsMode::smooth:
        return smooth_normals(mesh);
    case NormalsMode::automatic:
        break; // resolved above
    }
    return mesh;
}

} // namespace brougham
