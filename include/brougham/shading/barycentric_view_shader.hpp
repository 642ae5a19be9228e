#pragma once
// The `barycentric` view: each fragment's barycentric coordinates (λ0, λ1, λ2) in its mesh
// triangle as RGB, interpolated perspective-correctly (so they are the object-space weights,
// not screen-space ones; a clipped triangle keeps its original triangle's weights).
//
// A vertex shader sees one vertex, not one triangle corner, so the weights travel in the
// vertex colour of a de-indexed copy of the mesh: corner k of every triangle gets the k-th unit
// vector (barycentric_mesh below).

#include <glm/mat4x4.hpp>

#include "brougham/assets/mesh.hpp"
#include "brougham/raster/shader.hpp"

namespace brougham {

struct BarycentricViewShader {
    struct Varyings {
        glm::vec3 weights;
    };
    glm::mat4 clip_from_object{1.0f};

    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& in) const {
        return {clip_from_object * glm::vec4(in.position, 1.0f), {in.color}};
    }
    glm::vec4 fragment(const raster::Fragment<Varyings>& f) const {
        return glm::vec4(f.varyings.weights, 1.0f);
    }
};

// Positions only, three vertices per triangle, colours (1,0,0), (0,1,0), (0,0,1) in the mesh's
// corner order; the triangle order (and so the material ranges) is unchanged.
inline Mesh barycentric_mesh(const Mesh& mesh) {
    Mesh out;
    out.path = mesh.path;
    out.material_ranges = mesh.material_ranges;
    out.positions.reserve(mesh.indices.size());
    out.colors.reserve(mesh.indices.size());
    out.indices.reserve(mesh.indices.size());
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        out.positions.push_back(mesh.positions[mesh.indices[i]]);
        glm::vec3 weight(0.0f);
        weight[int(i % 3)] = 1.0f;
        out.colors.push_back(weight);
        out.indices.push_back(std::uint32_t(i));
    }
    return out;
}

} // namespace brougham
