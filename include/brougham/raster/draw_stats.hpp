#pragma once
// What a draw did: counts per stage and time per stage (for `--stats` and `bench`).

#include <cstdint>

namespace brougham::raster {

struct DrawStats {
    std::uint64_t triangles_in = 0;
    std::uint64_t culled = 0;     // back- or front-face culled
    std::uint64_t clipped = 0;    // cut by a clip plane (near, far or guard band)
    std::uint64_t rejected = 0;   // wholly outside the view volume or the viewport
    std::uint64_t degenerate = 0; // zero snapped area (dropped)
    std::uint64_t nonfinite = 0;  // NaN or infinite after transformation (dropped)
    std::uint64_t fragments = 0;  // (pixel, triangle) pairs that passed coverage

    double ms_vertex = 0, ms_clip_setup = 0, ms_binning = 0, ms_raster = 0;
    // Resolving the frame's samples into its outputs (raster/resolve.hpp); the tiled
    // rasterizer resolves inside its tile tasks, and this is their share of the pass.
    double ms_resolve = 0;
    // The whole shadow pass of a scene (fitting and drawing every shadow map); its own counts
    // and stage times are not in the fields above, which describe the frame's draws.
    double ms_shadow = 0;

    DrawStats& operator+=(const DrawStats& o) {
        triangles_in += o.triangles_in, culled += o.culled, clipped += o.clipped;
        rejected += o.rejected, degenerate += o.degenerate, nonfinite += o.nonfinite;
        fragments += o.fragments;
        ms_vertex += o.ms_vertex, ms_clip_setup += o.ms_clip_setup;
        ms_binning += o.ms_binning, ms_raster += o.ms_raster, ms_shadow += o.ms_shadow;
        ms_resolve += o.ms_resolve;
        return *this;
    }
};

} // namespace brougham::raster
