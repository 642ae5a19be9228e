#pragma once
// One tile's samples while a pass of the frame rasterizes it (raster/tiled_rasterizer.hpp):
// colour, depth and object id per sample and the overdraw count per pixel of at most
// tile_size × tile_size pixels, 28 B per sample (114 KiB at 1×), so the tile's pixels stay in
// the core's own cache while every bin of every draw reaches them. Each tile task takes the
// storage of the thread it runs on; nothing in it outlives the task but what it resolves or
// stores.
//
// A tile starts a pass from the background (its first pass), or from what an earlier pass of
// the same frame left (FrameCarry), or from a framebuffer that already holds an image (a draw
// into an existing framebuffer). FrameCarry is the full-frame state one pass hands the next
// when a frame's arena fills before its end: each sample's depth, and its colour only when a
// pixel has several samples (at 1× a pixel's colour follows from the last sample written, so
// a later pass resolves only the pixels it drew; raster/resolve.hpp, resolve_tile).

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "brougham/raster/detail/tile_grid.hpp"
#include "brougham/raster/detail/won_spans.hpp"
#include "brougham/raster/frame_outputs.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/render_target.hpp"

namespace brougham::raster {

// What a pass of a frame carries to the next when there is no framebuffer output to hold it.
class FrameCarry {
public:
    // Sized for the frame (allocated on the frame's first early pass only).
    void prepare(const FrameSpec& spec);
    std::size_t bytes() const { return (depths_.size() + 4 * colors_.size()) * sizeof(float); }

    std::vector<float>& depths() { return depths_; }
    std::vector<glm::vec4>& colors() { return colors_; } // empty at 1×

private:
    std::vector<float> depths_;
    std::vector<glm::vec4> colors_;
};

class TileSamples {
public:
    // A view of this storage holding `rect` of a frame of `spec`'s size.
    RenderTarget view(const TileRect& rect, const FrameSpec& spec);

    // Every sample of the view to the background, depth 1 and object id 0; overdraw 0.
    static void fill(const RenderTarget& view, const TileRect& rect, glm::vec4 background);
    // The view's samples, ids and overdraw from `fb` (pixel for pixel).
    static void load(const RenderTarget& view, const TileRect& rect, const Framebuffer& fb);
    // From an earlier pass: depths (and colours when there are several samples) from `carry`.
    // At 1× the depths are also kept as they were loaded (drawn_since) for resolve_tile; ids
    // and overdraw start at 0, since only a framebuffer output reads them.
    void load(const RenderTarget& view, const TileRect& rect, FrameCarry& carry);
    // What a later pass needs, into `carry`.
    static void store(const RenderTarget& view, const TileRect& rect, FrameCarry& carry);

    // The depths as load(…, carry) found them (1× only).
    const float* drawn_since() const { return since_.data(); }

    // Per pixel the id of the triangle that won it in a deferred pass (tile_raster.hpp), laid
    // out as the view's overdraw; and the first of `count` fresh ids for the next tile: ids
    // only grow, so an id left by an earlier tile never matches (on wrap-around every winner
    // is reset first).
    std::uint32_t* winners() { return winners_.data(); }
    std::uint32_t take_ids(std::uint64_t count);
    // Room for the winners sorted by triangle (raster/detail/won_spans.hpp).
    detail::WonSpans& won_spans() { return won_spans_; }

private:
    std::vector<glm::vec4> colors_;
    std::vector<float> depths_, since_;
    std::vector<std::uint32_t> ids_, overdraw_, winners_;
    std::uint32_t next_id_ = 1; // winners_ starts at 0: no id
    detail::WonSpans won_spans_;
};

} // namespace brougham::raster
