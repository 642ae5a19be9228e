#pragma once
// The loops of the 1× tile pass (raster/detail/tile_raster.hpp) that touch every pixel of a
// triangle's box before any shading, as SIMD kernels at the widest width the CPU has
// (raster/simd_target.hpp; Highway's per-target compilation in tile_kernels.cpp):
//
//   depth_pass_1x   deferred shading's first pass for one triangle: coverage block by block,
//                   then per 8-pixel block row the fragments counted, overdraw incremented,
//                   depth tested at the pixel centres and, where nearer, the depth and the
//                   triangle's id written;
//   depth_test_1x   the same for a triangle shaded at once by a shader that never discards:
//                   the passing pixels' depths written and their bits returned per row, for
//                   the pixel stage to shade and write colour and id there (a triangle's own
//                   pixels never overlap, so writing its depths first changes no bit);
//
// Both give the bits of the scalar loops they stand for (pixel_stage.hpp, test_span_depth_1x):
// coverage stays the int64 edge arithmetic of block_coverage.hpp, and each lane's depth is
// (a·dx + b·dy) + c with dx = (float(x) + 0.5) − rx, clamped by the compare-and-select that
// std::max and std::min are (NaN stays NaN and never passes), with no FMA and no reduction.
// Preconditions: the target is a tile's own storage (raster/detail/tile_samples.hpp), whose
// rows hold the tile's whole 64-pixel width, so every 8-pixel block row on the tile's grid lies
// in it (the lanes past the frame's edge are never covered, and are stored back unchanged).

#include <cstdint>

#include "brougham/raster/detail/block_coverage.hpp"
#include "brougham/raster/detail/tile_grid.hpp"
#include "brougham/raster/plane.hpp"
#include "brougham/raster/render_target.hpp"

namespace brougham::raster::detail {

// What the first pass needs of a set-up triangle: its edges, its depth plane and its pixel box.
struct DepthPassTriangle {
    TriangleEdges edges;
    Plane depth;
    float reference_x = 0, reference_y = 0; // the planes' shared reference point
    int min_x = 0, min_y = 0, max_x = 0, max_y = 0;
};

// The first pass of `tri` (the id `id`) inside `tile`: target's depths, overdraw and `winners`
// (laid out as the target's pixels). Adds the covered pixels to `fragments`.
void depth_pass_1x(const DepthPassTriangle& tri, std::uint32_t id, const TileRect& tile,
                   const RenderTarget& target, std::uint32_t* winners, std::uint64_t& fragments);

// depth_pass_1x without winners: passed[y − tile.y0] gets bit x − tile.x0 for each passing
// pixel (x, y) (rows of the triangle's box in the tile are cleared first; `passed` holds a
// row per tile row).
void depth_test_1x(const DepthPassTriangle& tri, const TileRect& tile, const RenderTarget& target,
                   std::uint64_t* passed, std::uint64_t& fragments);

} // namespace brougham::raster::detail
