#pragma once
// Triangulating one large polygon in O(n log n), for the faces the OBJ loader takes out of
// tinyobjloader's hands (obj_text.hpp): its ear clipping takes quadratic time and more, which a
// single face of 100 000 corners turns into minutes.
//
// The polygon is projected onto the coordinate plane its Newell normal is most perpendicular
// to, split into y-monotone pieces by a plane sweep (de Berg et al., "Computational Geometry",
// ch. 3: start, split, end, merge and regular vertices, each diagonal to the helper of the edge
// left of it), and each piece is triangulated with the stack of that chapter. Each triangle
// lists its corners in the face's own order (the lower index first), so every triangle of a
// simple polygon keeps the face's winding.
//
// A polygon that is not simple (self-intersecting, repeated corners, all on one line) has no
// triangulation; when the sweep's result is not n − 2 triangles covering the polygon's area
// exactly once, the polygon is fanned from its first corner instead. Either way the result is
// n − 2 triangles, deterministic, in O(n log n) time and O(n) memory.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace brougham {

// Triangles as indices into `corners` (corners.size() ≥ 3).
std::vector<std::array<std::uint32_t, 3>> triangulate_polygon(std::span<const glm::dvec3> corners);

} // namespace brougham
