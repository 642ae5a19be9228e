#pragma once
// Vertex stage: each mesh vertex (SoA arrays) through the shader's vertex() to a ClipVertex.

#include <bit>
#include <cstddef>

#include "brougham/assets/mesh.hpp"
#include "brougham/raster/clip_vertex.hpp"
#include "brougham/raster/shader.hpp"

namespace brougham::raster {

template <class S>
using ClipVertexOf = ClipVertex<varying_count<typename S::Varyings>>;

inline VertexAttributes fetch_vertex(const Mesh& mesh, std::size_t i) {
    VertexAttributes a;
    a.position = mesh.positions[i];
    if (!mesh.normals.empty()) a.normal = mesh.normals[i];
    if (!mesh.uvs.empty()) a.uv = mesh.uvs[i];
    if (!mesh.colors.empty()) a.color = mesh.colors[i];
    return a;
}

template <Shader S>
ClipVertexOf<S> shade_vertex(const S& shader, const Mesh& mesh, std::size_t i) {
    const ShadedVertex<typename S::Varyings> shaded = shader.vertex(fetch_vertex(mesh, i));
    ClipVertexOf<S> out;
    out.position = shaded.clip_position;
    // By value rather than by memcpy, which reads the shaded vertex back from the stack in
    // pieces of other sizes than were stored: a store-forwarding stall on every vertex.
    if constexpr (varying_count < typename S::Varyings >> 0)
        out.varyings = std::bit_cast<decltype(out.varyings)>(shaded.varyings);
    return out;
}

// Whether triangle t's vertices are 3t, 3t + 1 and 3t + 2 for every t: each vertex serves one
// triangle, as in a mesh with flat normals. Such a mesh needs no vertex stage of its own: each
// vertex can be shaded where its triangle is assembled (raster/tiled_rasterizer.hpp), and the
// clip vertices never make a round trip through memory.
inline bool vertices_in_index_order(const Mesh& mesh) {
    for (std::size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] != i) return false;
    return true;
}

// Vertices [begin, end) of `mesh` into out[begin, end).
template <Shader S>
void run_vertex_stage(const S& shader, const Mesh& mesh, std::size_t begin, std::size_t end,
                      ClipVertexOf<S>* out) {
    for (std::size_t i = begin; i < end; ++i) out[i] = shade_vertex(shader, mesh, i);
}

} // namespace brougham::raster
