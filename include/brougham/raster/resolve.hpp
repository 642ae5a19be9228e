#pragma once
// Resolve: the framebuffer's samples → one value per pixel, ready to be written.
//
//   colour   mean of the samples, in linear light (a box filter: MSAA's standard resolve);
//   coverage the fraction of samples some triangle drew (depth < 1);
//   depth    planar depth −z_camera of the nearest sample, +inf where nothing was drawn.
//
// Every pixel depends only on its own samples, so rows are resolved in parallel bands and the
// result is the same bits for any thread count.

#include "brougham/image/image.hpp"
#include "brougham/math/camera.hpp"
#include "brougham/raster/framebuffer.hpp"

namespace brougham {

// Resolves into `out`, reusing its buffers: once they have the framebuffer's size a frame
// allocates nothing (steady-state rendering keeps one Image). Sets width, height, color,
// coverage, depth and the two matrices; leaves aovs, scene_path and exposure as they are.
// threads ≤ 0: all cores; 1 resolves on the calling thread.
void resolve_framebuffer(const Framebuffer& fb, const Camera& camera, Image& out, int threads);

// The same into a fresh Image, on the calling thread.
Image resolve_framebuffer(const Framebuffer& fb, const Camera& camera);

// Planar depth (−z in camera space) of window depth z_w ∈ [0, 1) for this camera's projection.
double planar_depth(const Camera& camera, float window_z);

} // namespace brougham
