#pragma once
// What one draw asks of the rasterizer besides the mesh and the shader.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace brougham::raster {

// Which faces set-up drops, by the sign of their snapped area (raster/triangle_setup.hpp).
enum class FaceCull { none, back, front };

struct DrawSettings {
    FaceCull cull = FaceCull::back;
    bool mirrored = false;       // det(world_from_object) < 0: front faces wind the other way
    std::uint32_t object_id = 1; // written per sample (0 means "nothing drawn")

    // The triangles drawn: [first_triangle, first_triangle + triangle_count) of the mesh,
    // clipped to the mesh (a per-material range draws its own slice with its own uniforms).
    // The default draws every triangle.
    std::uint32_t first_triangle = 0;
    std::uint32_t triangle_count = std::numeric_limits<std::uint32_t>::max();

    // The half-open triangle range [first, last) of a mesh with `mesh_triangles` triangles.
    struct TriangleRange {
        std::size_t first, last;
    };
    TriangleRange triangles_of(std::size_t mesh_triangles) const {
        const std::size_t first = std::min<std::size_t>(first_triangle, mesh_triangles);
        return {first, first + std::min<std::size_t>(triangle_count, mesh_triangles - first)};
    }
};

} // namespace brougham::raster
