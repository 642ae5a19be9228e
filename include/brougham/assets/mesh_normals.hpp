#pragma once
// Per-object vertex normals: the file's, flat or smooth (the scene's `normals = ...`).
//
// - file:      the file's normals; the mesh must have one per vertex (the loader keeps them only
//              when every face corner has one), else brougham::Error naming the file.
// - flat:      vertices are unshared (three per triangle, attributes copied) and each gets its
//              triangle's unit face normal, normalize(cross(p1 − p0, p2 − p0)) — counter-clockwise
//              front faces point their normal at the viewer. Zero-area (or non-finite) triangles
//              get (0, 0, 0).
// - smooth:    each vertex gets the normalized sum of the cross products (so weighted by area)
//              of every triangle touching its `position_id` — vertices split only by a uv or
//              normal seam share one normal, so seams do not crease. A zero sum gives (0, 0, 0).
//              Without position_ids, each vertex is its own point.
// - automatic: file when the mesh has normals, else flat.
// Triangle order, material ranges, uvs, colours and position_ids are kept. Results are
// deterministic: sums run over triangles in order, never over hash-map iteration.

#include "brougham/assets/mesh.hpp"

namespace brougham {

// The scene's `normals = "auto" | "file" | "flat" | "smooth"`.
enum class NormalsMode { automatic, file, flat, smooth };

// True when `mesh` carries one normal per vertex (from the file).
bool has_vertex_normals(const Mesh& mesh);

// The mode `automatic` stands for on this mesh (file or flat); other modes are returned as is.
NormalsMode resolve_normals_mode(const Mesh& mesh, NormalsMode mode);

// A copy of `mesh` with normals computed as `mode` says (see above).
Mesh with_normals(const Mesh& mesh, NormalsMode mode);

} // namespace brougham
