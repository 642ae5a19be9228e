#pragma once
// Mesh bounds and the `fit = true` transform.
//
// Only vertices used by a triangle count. The centre c is the centre of their axis-aligned
// bounding box (0.5 · (min + max)), the radius r the largest distance from c to one of them
// (object-space units). fit_matrix = scale(1/r) · translate(−c): it maps the mesh into the unit
// sphere about the origin, and is applied before the object's own transform.
// This is the definition `--fit` has in llvmpipe_ref, the Mesa llvmpipe reference harness that
// bench/compare_llvmpipe.py runs beside brougham, so the two renders of a mesh line up.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "brougham/assets/mesh.hpp"

namespace brougham {

struct MeshBounds {
    bool empty = true;   // no triangles: the other fields are zero
    glm::vec3 min{0.0f}; // component-wise minimum over used vertices
    glm::vec3 max{0.0f}; // component-wise maximum
    glm::vec3 center{0.0f};
    float radius = 0.0f; // largest |p − center|
};

MeshBounds mesh_bounds(const Mesh& mesh);

// scale(1/r) · translate(−c). Identity for a mesh without triangles; translate(−c) alone when
// r is 0 (every used vertex at one point) or not finite, rather than an infinite scale.
glm::mat4 fit_matrix(const Mesh& mesh);

} // namespace brougham
