#pragma once
// One set-up triangle inside one tile, block by block: the tiled rasterizer's raster stage
// (raster/tiled_rasterizer.hpp). 8×8 blocks are rejected or accepted whole from the edge
// functions at their extremes, and only partial blocks test sample by sample; the covered
// pixels go to the pixel stage (raster/pixel_stage.hpp) with the coverage masks the reference
// rasterizer computes, so they get the same bits.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <span>

#include "brougham/raster/detail/block_coverage.hpp"
#include "brougham/raster/detail/tile_grid.hpp"
#include "brougham/raster/detail/tile_kernels.hpp"
#include "brougham/raster/detail/won_spans.hpp"
#include "brougham/raster/draw_call.hpp"
#include "brougham/raster/pixel_stage.hpp"
#include "brougham/raster/render_target.hpp"
#include "brougham/raster/shader.hpp"
#include "brougham/raster/triangle_setup.hpp"

namespace brougham::raster::detail {

// Where the samples of a block can lie, in sub-pixel units: the box spanned by the sample
// pattern over the block's pixels. An edge function is linear, so its extremes over the box
// are at the corners.
struct SampleBox {
    std::int64_t x0, y0, x1, y1;
};

inline SampleBox sample_box(int bx0, int by0, int bx1, int by1, int samples) {
    std::int64_t lo_x = subpixel_scale, hi_x = 0, lo_y = subpixel_scale, hi_y = 0;
    for (const FixedPoint2& s : sample_pattern(samples)) {
        lo_x = std::min(lo_x, s.x), hi_x = std::max(hi_x, s.x);
        lo_y = std::min(lo_y, s.y), hi_y = std::max(hi_y, s.y);
    }
    return {bx0 * subpixel_scale + lo_x, by0 * subpixel_scale + lo_y, bx1 * subpixel_scale + hi_x,
            by1 * subpixel_scale + hi_y};
}

template <int N>
BlockCoverage classify_block(const SetupTriangle<N>& tri, const SampleBox& box) {
    bool full = true;
    for (const EdgeFunction& e : tri.edges) {
        const int inside = int(e.inside(box.x0, box.y0)) + int(e.inside(box.x1, box.y0)) +
                           int(e.inside(box.x0, box.y1)) + int(e.inside(box.x1, box.y1));
        if (inside == 0) return BlockCoverage::none;
        if (inside != 4) full = false;
    }
    return full ? BlockCoverage::full : BlockCoverage::partial;
}

// The coverage mask of a fully covered block of columns × rows pixels.
inline std::uint64_t full_block_mask(int columns, int rows) {
    const std::uint64_t row_bits = (std::uint64_t(1) << columns) - 1;
    std::uint64_t mask = 0;
    for (int row = 0; row < rows; ++row) mask |= row_bits << (8 * row);
    return mask;
}

// The 1× path: the sample is the pixel centre. Blocks are 8 pixels wide on the tile's own
// 8-pixel grid (tiles are 64 wide), so a block row never leaves the tile; they are
// classified from the edge functions' extremes over their pixel centres, and a partial
// block gets its 64-bit coverage mask from 8-lane integer rows
// (raster/detail/block_coverage.hpp). Calls span(x0, y, mask) for each span of W pixels (4 or
// 8: raster/shader.hpp) of a block row that the triangle covers (bit i of mask for pixel
// (x0 + i, y), never 0). The target is the tile's own storage, whose rows are the tile's whole
// width, so a span cut by the frame's right edge still lies in it (its lanes past the edge are
// never covered). Pixel order only matters within one triangle's fragments, which never
// overlap, so block and lane order do not change bits.
template <int W, int N, class Span>
void for_each_covered_span_1x(const SetupTriangle<N>& tri, const TileRect& tile, int frame_width,
                              Span&& span) {
    constexpr int block = coverage_block;
    const int x_lo = std::max(tri.min_x, tile.x0), x_hi = std::min(tri.max_x, tile.x1);
    const int y_lo = std::max(tri.min_y, tile.y0), y_hi = std::min(tri.max_y, tile.y1);
    const TriangleEdges edges = TriangleEdges::of(tri);
    const int first_bx = tile.x0 + ((x_lo - tile.x0) / block) * block;
    for (int by = y_lo; by <= y_hi; by += block) {
        const int rows = std::min(block, y_hi - by + 1);
        for (int bx = first_bx; bx <= x_hi; bx += block) {
            const int columns = std::min(block, frame_width - bx);
            // The triangle's own columns of the block: coverage is only evaluated there.
            const int first_column = std::max(x_lo - bx, 0);
            const int last_column = std::min(x_hi - bx, columns - 1);
            const BlockCoverage coverage =
                edges.classify(bx + first_column, by, bx + last_column, by + rows - 1);
            if (coverage == BlockCoverage::none) continue;
            const int width = last_column - first_column + 1;
            const std::uint64_t mask = coverage == BlockCoverage::full
                                           ? full_block_mask(width, rows) << first_column
                                           : edges.coverage_1x(bx, by, first_column, width, rows);
            constexpr std::uint32_t span_mask = (1u << W) - 1;
            for (int row = 0; row < rows; ++row)
                for (int first = 0; first < block; first += W) {
                    const std::uint32_t bits = std::uint32_t(mask >> (8 * row + first)) & span_mask;
                    if (bits != 0) span(bx + first, by + row, bits);
                }
        }
    }
}

// What the kernels of tile_kernels.hpp take of a set-up triangle.
template <int N>
DepthPassTriangle depth_pass_triangle(const SetupTriangle<N>& tri) {
    return {TriangleEdges::of(tri),
            tri.depth,
            tri.reference_x(),
            tri.reference_y(),
            tri.min_x,
            tri.min_y,
            tri.max_x,
            tri.max_y};
}

// A triangle whose box in the tile has at least this many pixels, drawn with a shader that
// never discards, has its depths tested and written by the SIMD kernel (depth_test_1x) before
// the pixel stage shades the pixels that passed; a smaller one (most of a dense mesh's) costs
// less through the span loop, which tests and shades span by span. The same bits either way.
inline constexpr int depth_kernel_min_pixels = 64;

template <int W, Shader S, int N>
void rasterize_in_tile_1x(const S& shader, const SetupTriangle<N>& tri, const TileRect& tile,
                          const DrawSettings& settings, const RenderTarget& target,
                          std::uint64_t& fragments) {
    const int x_lo = std::max(tri.min_x, tile.x0), x_hi = std::min(tri.max_x, tile.x1);
    const int y_lo = std::max(tri.min_y, tile.y0), y_hi = std::min(tri.max_y, tile.y1);
    if ((x_hi - x_lo + 1) * (y_hi - y_lo + 1) < depth_kernel_min_pixels || may_discard(shader)) {
        for_each_covered_span_1x<W>(
            tri, tile, target.width, [&](int x0, int y, std::uint32_t covered) {
                shade_span_1x<W>(shader, tri, x0, y, covered, settings, target, fragments);
            });
        return;
    }
    std::uint64_t passed[tile_size]; // per tile row, bit x − tile.x0
    depth_test_1x(depth_pass_triangle(tri), tile, target, passed, fragments);
    const int first_x = tile.x0 + ((x_lo - tile.x0) / W) * W;
    for (int y = y_lo; y <= y_hi; ++y) {
        const std::uint64_t row = passed[y - tile.y0];
        if (row == 0) continue;
        for (int x0 = first_x; x0 <= x_hi; x0 += W) {
            const std::uint32_t lanes = std::uint32_t(row >> (x0 - tile.x0)) & ((1u << W) - 1u);
            if (lanes == 0) continue;
            SpanColors<W> out;
            shade_span_lanes_1x<W>(shader, tri, x0, y, lanes, out);
            write_span_1x<W>(x0, y, out, nullptr, settings.object_id, target);
        }
    }
}

// Deferred shading at 1×, for a run of draws whose shaders never discard (may_discard in
// raster/shader.hpp). The first pass takes each triangle in order and does everything the
// pixel stage does but shade: it counts fragments and overdraw, tests depth and, where a
// fragment passes, writes its depth and records the triangle's id as the pixel's winner. The
// second pass takes the same triangles in the same order (the same ids) and shades each at the
// pixels it won (the spans the won-spans index of raster/detail/won_spans.hpp sorted to its id),
// writing colour and object id. A pixel's last passing fragment is the one
// whose colour, depth and id the immediate pixel stage leaves, and every triangle's later
// fragments are nearer, so the winner of the first pass is that fragment: the same bits, with
// each pixel shaded once however many triangles cover it. Ids only grow within a tile's
// storage, so a winner left from another tile or an earlier run never matches.
template <int N>
void depth_in_tile_1x(const SetupTriangle<N>& tri, std::uint32_t id, const TileRect& tile,
                      const RenderTarget& target, std::uint32_t* winners,
                      std::uint64_t& fragments) {
    depth_pass_1x(depth_pass_triangle(tri), id, tile, target, winners, fragments);
}

template <int W, Shader S, int N>
void shade_won_in_tile_1x(const S& shader, const SetupTriangle<N>& tri,
                          std::span<const WonSpan> won, const DrawSettings& settings,
                          const RenderTarget& target) {
    for (const WonSpan& span : won)
        for (int first = 0; first < coverage_block; first += W) {
            const std::uint32_t lanes = (span.lanes >> first) & ((1u << W) - 1u);
            if (lanes == 0) continue;
            SpanColors<W> out;
            shade_span_lanes_1x<W>(shader, tri, span.x0 + first, span.y, lanes, out);
            write_span_1x<W>(span.x0 + first, span.y, out, nullptr, settings.object_id, target);
        }
}

// One triangle inside one tile (inclusive pixel bounds), at any sample count; spans of W
// pixels at 1×.
template <int W, Shader S, int N>
void rasterize_in_tile(const S& shader, const SetupTriangle<N>& tri, const TileRect& tile,
                       const DrawSettings& settings, const RenderTarget& target,
                       std::uint64_t& fragments) {
    constexpr int block = coverage_block;
    const int x_lo = std::max(tri.min_x, tile.x0), x_hi = std::min(tri.max_x, tile.x1);
    const int y_lo = std::max(tri.min_y, tile.y0), y_hi = std::min(tri.max_y, tile.y1);
    if (target.samples == 1) {
        rasterize_in_tile_1x<W>(shader, tri, tile, settings, target, fragments);
        return;
    }
    const std::uint32_t all_samples = (1u << target.samples) - 1;
    for (int by = y_lo; by <= y_hi; by += block) {
        const int by1 = std::min(by + block - 1, y_hi);
        for (int bx = x_lo; bx <= x_hi; bx += block) {
            const int bx1 = std::min(bx + block - 1, x_hi);
            const BlockCoverage coverage =
                classify_block(tri, sample_box(bx, by, bx1, by1, target.samples));
            if (coverage == BlockCoverage::none) continue;
            for (int y = by; y <= by1; ++y)
                for (int x = bx; x <= bx1; ++x) {
                    const std::uint32_t mask = coverage == BlockCoverage::full
                                                   ? all_samples
                                                   : coverage_mask(tri, x, y, target.samples);
                    if (mask) shade_pixel(shader, tri, x, y, mask, settings, target, fragments);
                }
        }
    }
}

} // namespace brougham::raster::detail
