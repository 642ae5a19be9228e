#pragma once
// Resolve: a frame's samples → one value per pixel, ready to be written.
//
//   colour   mean of the samples, in linear light (a box filter: MSAA's standard resolve),
//            summed from 0 in sample order (so −0 becomes +0) and scaled by 1/samples;
//   coverage the fraction of samples some triangle drew (depth < 1);
//   depth    planar depth −z_camera of the nearest sample, +inf where nothing was drawn.
//
// Every pixel depends only on its own samples, so a frame resolves tile by tile, or in row
// bands of a whole framebuffer, in any order and on any number of threads, with the same bits:
// resolve_tile is the one place that computes a pixel's values, for every output of
// raster/frame_outputs.hpp.

#include <cstddef>

#include "brougham/image/image.hpp"
#include "brougham/math/camera.hpp"
#include "brougham/raster/detail/tile_grid.hpp"
#include "brougham/raster/frame_outputs.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/render_target.hpp"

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

namespace raster {

// Pixels of `rect` from the samples that `samples` views (a tile's own storage, or a whole
// framebuffer) into every output; a framebuffer output that is the very array `samples` views
// is left alone. `drawn_since`, when given (1× only), holds the depths the samples had before
// the pass that drew them (the layout of samples.depths): only the pixels whose depth went
// down since are resolved — at 1× a pixel's values follow from the last sample written, and
// the others already hold theirs from an earlier pass. Returns the NaN colour components
// written to rgb8.
std::size_t resolve_tile(const RenderTarget& samples, const TileRect& rect,
                         const FrameOutputs& outputs, const float* drawn_since = nullptr);

// Pixels of `rect` that no triangle touched: what resolve_tile writes for samples that all
// hold the frame's background, depth 1, object id 0, and no fragment.
void resolve_background(const FrameSpec& spec, const TileRect& rect, const FrameOutputs& outputs);

// Every pixel of `fb` into the outputs (a framebuffer output that is `fb` itself is left as it
// is), in row bands on `threads` threads (≤ 0: all cores). Returns the NaN components.
std::size_t resolve_outputs(const Framebuffer& fb, const FrameOutputs& outputs, int threads);

// What a frame's end adds to its outputs: the image's camera matrices and the rgb8 NaN count.
void finish_outputs(const FrameSpec& spec, const FrameOutputs& outputs, std::size_t nan_components);

} // namespace raster

} // namespace brougham
