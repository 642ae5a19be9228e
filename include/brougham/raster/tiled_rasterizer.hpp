#pragma once
// The tiled rasterizer: the production path, bit-identical to the reference rasterizer.
//
// The stage list of one draw (each stage parallel, each writing its own slots, so the result
// never depends on timing or on the thread count):
//   vertex stage     vertex chunks in parallel                             (vertex_stage.hpp)
//   primitive stage  fixed triangle ranges in parallel, each keeping its own set-up triangles
//                    in submission order                                   (primitive_stage.hpp)
//   binning          per range, the ids of its triangles into 64×64-pixel tiles
//   raster stage     tiles in parallel: one task owns one tile and walks the ranges' bins in
//                    range order (= submission order); per triangle, 8×8 blocks are rejected
//                    or accepted whole from the edge functions at the block's corners, and only
//                    partial blocks test sample by sample
//   pixel stage      the reference's own shade_pixel, at 1× by spans       (pixel_stage.hpp)
//                    (shade_span_1x: the same expressions lane by lane)
// Large draws go through these stages in batches of ranges_per_batch ranges (in order), so the
// set-up triangles held at once stay bounded (~350 B each) whatever the mesh size.
// The rasterizer keeps that working memory (clip vertices, set-up triangles, bins) between its
// draws, so a frame does not fault tens of MB of fresh pages in again: where a page fault costs
// microseconds (a VM), the faults would outweigh the vertex and set-up stages' own work
// (bench/RESULTS.md, "Figures moved out of the code"). One draw at a time per rasterizer.
// The same set-up triangles reach each pixel in the same order with the same coverage masks as
// in the reference rasterizer, and the pixel stage is shared code: hence the same bits.

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <memory>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "brougham/assets/mesh.hpp"
#include "brougham/core/stopwatch.hpp"
#include "brougham/raster/detail/block_coverage.hpp"
#include "brougham/raster/detail/tile_bins.hpp"
#include "brougham/raster/detail/tile_grid.hpp"
#include "brougham/raster/draw_call.hpp"
#include "brougham/raster/draw_stats.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/pixel_stage.hpp"
#include "brougham/raster/primitive_stage.hpp"
#include "brougham/raster/vertex_stage.hpp"

namespace brougham::raster {

class TiledRasterizer {
public:
    // Triangles per primitive-stage range and vertices per vertex-stage chunk. Fixed sizes (not
    // derived from the thread count) keep the work split, and so the output, the same anywhere.
    static constexpr std::size_t triangles_per_range = 4096;
    static constexpr std::size_t vertices_per_chunk = 4096;
    static constexpr int block_size = coverage_block;   // pixels per side of a coverage block
    static constexpr std::size_t ranges_per_batch = 16; // 65,536 triangles (~30 MB) per batch

    // threads ≤ 0: the hardware thread count.
    explicit TiledRasterizer(int threads = 0)
        : arena_(threads > 0 ? threads : tbb::this_task_arena::max_concurrency()) {}

    int threads() const { return arena_.max_concurrency(); }

    template <Shader S>
    void draw(const Mesh& mesh, const S& shader, const DrawSettings& settings, Framebuffer& fb,
              DrawStats& stats) {
        constexpr int N = varying_count<typename S::Varyings>;
        arena_.execute([&] { draw_in_arena<S, N>(mesh, shader, settings, fb, stats); });
    }

private:
    template <int N>
    struct Range {
        std::vector<SetupTriangle<N>> triangles;
        TileBins bins; // per tile: indices into `triangles`
        DrawStats stats;
    };

    // A draw's working memory, kept for the next draw with the same varying count.
    struct AnyDrawMemory {
        virtual ~AnyDrawMemory() = default;
    };
    template <int N>
    struct DrawMemory final : AnyDrawMemory {
        std::vector<ClipVertex<N>> vertices;
        std::vector<Range<N>> ranges;
        std::vector<std::uint64_t> tile_fragments;
    };

    template <int N>
    DrawMemory<N>& memory_for() {
        std::unique_ptr<AnyDrawMemory>& slot = memory_[N];
        if (!slot) slot = std::make_unique<DrawMemory<N>>();
        return static_cast<DrawMemory<N>&>(*slot);
    }

    template <Shader S, int N>
    void draw_in_arena(const Mesh& mesh, const S& shader, const DrawSettings& settings,
                       Framebuffer& fb, DrawStats& stats) {
        Stopwatch timer;
        DrawMemory<N>& memory = memory_for<N>();
        const std::size_t vertex_count = mesh.vertex_count();
        std::vector<ClipVertex<N>>& vertices = memory.vertices; // every slot is written below
        vertices.resize(vertex_count);
        tbb::parallel_for(
            std::size_t(0), (vertex_count + vertices_per_chunk - 1) / vertices_per_chunk,
            [&](std::size_t chunk) {
                const std::size_t begin = chunk * vertices_per_chunk;
                const std::size_t end = std::min(vertex_count, begin + vertices_per_chunk);
                run_vertex_stage(shader, mesh, begin, end, vertices.data());
            });
        stats.ms_vertex += timer.lap_ms();

        const Viewport viewport{fb.width(), fb.height()};
        const TileGrid grid(fb.width(), fb.height());
        const RenderTarget target = RenderTarget::of(fb);
        // The draw's triangles [draw_first, draw_last), split into fixed ranges from its start.
        const DrawSettings::TriangleRange drawn = settings.triangles_of(mesh.triangle_count());
        const std::size_t draw_first = drawn.first, draw_last = drawn.last;
        const std::size_t triangle_count = draw_last - draw_first;
        const std::size_t range_count =
            (triangle_count + triangles_per_range - 1) / triangles_per_range;
        std::vector<Range<N>>& ranges = memory.ranges; // each range is cleared before use
        ranges.resize(std::max(ranges.size(), std::min(range_count, ranges_per_batch)));
        std::vector<std::uint64_t>& fragments = memory.tile_fragments;
        fragments.assign(std::size_t(grid.tile_count()), 0);
        const VaryingMask fit = varyings_read_by(shader);
        for (std::size_t batch = 0; batch < range_count; batch += ranges_per_batch) {
            const std::size_t batch_ranges = std::min(ranges_per_batch, range_count - batch);
            tbb::parallel_for(std::size_t(0), batch_ranges, [&](std::size_t r) {
                Range<N>& range = ranges[r];
                range.triangles.clear();
                range.stats = DrawStats{};
                const std::size_t first = draw_first + (batch + r) * triangles_per_range;
                const std::size_t last = std::min(draw_last, first + triangles_per_range);
                // Reserved up front: growing by doubling would copy every set-up triangle
                // again. (A clipped triangle may fan into several; that rare case grows.)
                range.triangles.reserve(last - first);
                run_primitive_stage(vertices.data(), mesh.indices.data(), first, last, viewport,
                                    settings, fit, range.stats, [&](const SetupTriangle<N>& tri) {
                                        range.triangles.push_back(tri);
                                    });
            });
            for (std::size_t r = 0; r < batch_ranges; ++r) stats += ranges[r].stats;
            stats.ms_clip_setup += timer.lap_ms();

            tbb::parallel_for(std::size_t(0), batch_ranges, [&](std::size_t r) {
                Range<N>& range = ranges[r];
                range.bins.build(grid, std::uint32_t(range.triangles.size()),
                                 [&](std::uint32_t t, auto&& box) {
                                     const SetupTriangle<N>& tri = range.triangles[t];
                                     box(tri.min_x, tri.min_y, tri.max_x, tri.max_y);
                                 });
            });
            stats.ms_binning += timer.lap_ms();

            tbb::parallel_for(0, grid.tile_count(), [&](int tile) {
                const TileRect rect = grid.rect(tile);
                std::uint64_t& tile_fragments = fragments[std::size_t(tile)];
                for (std::size_t r = 0; r < batch_ranges; ++r) {
                    const Range<N>& range = ranges[r];
                    for (const std::uint32_t* t = range.bins.begin(tile); t != range.bins.end(tile);
                         ++t)
                        rasterize_in_tile(shader, range.triangles[*t], rect, settings, target,
                                          tile_fragments);
                }
            });
            stats.ms_raster += timer.lap_ms();
        }
        for (const std::uint64_t f : fragments) stats.fragments += f;
    }

    // Where the samples of a block can lie, in sub-pixel units: the box spanned by the sample
    // pattern over the block's pixels. An edge function is linear, so its extremes over the box
    // are at the corners.
    struct SampleBox {
        std::int64_t x0, y0, x1, y1;
    };

    static SampleBox sample_box(int bx0, int by0, int bx1, int by1, int samples) {
        std::int64_t lo_x = subpixel_scale, hi_x = 0, lo_y = subpixel_scale, hi_y = 0;
        for (const FixedPoint2& s : sample_pattern(samples)) {
            lo_x = std::min(lo_x, s.x), hi_x = std::max(hi_x, s.x);
            lo_y = std::min(lo_y, s.y), hi_y = std::max(hi_y, s.y);
        }
        return {bx0 * subpixel_scale + lo_x, by0 * subpixel_scale + lo_y,
                bx1 * subpixel_scale + hi_x, by1 * subpixel_scale + hi_y};
    }

    template <int N>
    static BlockCoverage classify_block(const SetupTriangle<N>& tri, const SampleBox& box) {
        bool full = true;
        for (const EdgeFunction& e : tri.edges) {
            const int inside = int(e.inside(box.x0, box.y0)) + int(e.inside(box.x1, box.y0)) +
                               int(e.inside(box.x0, box.y1)) + int(e.inside(box.x1, box.y1));
            if (inside == 0) return BlockCoverage::none;
            if (inside != 4) full = false;
        }
        return full ? BlockCoverage::full : BlockCoverage::partial;
    }

    // One triangle inside one tile, block by block.
    template <Shader S, int N>
    static void rasterize_in_tile(const S& shader, const SetupTriangle<N>& tri,
                                  const TileRect& tile, const DrawSettings& settings,
                                  const RenderTarget& target, std::uint64_t& fragments) {
        const int x_lo = std::max(tri.min_x, tile.x0), x_hi = std::min(tri.max_x, tile.x1);
        const int y_lo = std::max(tri.min_y, tile.y0), y_hi = std::min(tri.max_y, tile.y1);
        if (target.samples == 1) {
            rasterize_in_tile_1x(shader, tri, tile.x0, x_lo, y_lo, x_hi, y_hi, settings, target,
                                 fragments);
            return;
        }
        const std::uint32_t all_samples = (1u << target.samples) - 1;
        for (int by = y_lo; by <= y_hi; by += block_size) {
            const int by1 = std::min(by + block_size - 1, y_hi);
            for (int bx = x_lo; bx <= x_hi; bx += block_size) {
                const int bx1 = std::min(bx + block_size - 1, x_hi);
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

    // The 1× path: the sample is the pixel centre. Blocks are 8 pixels wide on the tile's own
    // 8-pixel grid (tiles are 64 wide), so a block row never leaves the tile; they are
    // classified from the edge functions' extremes over their pixel centres, and a partial
    // block gets its 64-bit coverage mask from 8-lane integer rows
    // (raster/detail/block_coverage.hpp). Each block row goes to the pixel stage as spans of
    // span_lanes pixels (shade_span_1x); a span cut short by the framebuffer's right edge goes
    // pixel by pixel. Pixel order only matters within one triangle's fragments, which never
    // overlap, so block and lane order do not change bits.
    template <Shader S, int N>
    static void rasterize_in_tile_1x(const S& shader, const SetupTriangle<N>& tri, int tile_x0,
                                     int x_lo, int y_lo, int x_hi, int y_hi,
                                     const DrawSettings& settings, const RenderTarget& target,
                                     std::uint64_t& fragments) {
        const TriangleEdges edges = TriangleEdges::of(tri);
        const int first_bx = tile_x0 + ((x_lo - tile_x0) / block_size) * block_size;
        for (int by = y_lo; by <= y_hi; by += block_size) {
            const int rows = std::min(block_size, y_hi - by + 1);
            for (int bx = first_bx; bx <= x_hi; bx += block_size) {
                const int columns = std::min(block_size, target.width - bx);
                // The triangle's own columns of the block: coverage is only evaluated there.
                const int first_column = std::max(x_lo - bx, 0);
                const int last_column = std::min(x_hi - bx, columns - 1);
                const BlockCoverage coverage =
                    edges.classify(bx + first_column, by, bx + last_column, by + rows - 1);
                if (coverage == BlockCoverage::none) continue;
                const int width = last_column - first_column + 1;
                const std::uint64_t mask =
                    coverage == BlockCoverage::full
                        ? full_block_mask(width, rows) << first_column
                        : edges.coverage_1x(bx, by, first_column, width, rows);
                constexpr std::uint32_t span_mask = (1u << span_lanes) - 1;
                for (int row = 0; row < rows; ++row)
                    for (int first = 0; first < block_size; first += span_lanes) {
                        const std::uint32_t span =
                            std::uint32_t(mask >> (8 * row + first)) & span_mask;
                        if (span == 0) continue;
                        if (first + span_lanes <= columns) {
                            shade_span_1x(shader, tri, bx + first, by + row, span, settings, target,
                                          fragments);
                            continue;
                        }
                        for (std::uint32_t bits = span; bits != 0; bits &= bits - 1)
                            shade_pixel(shader, tri, bx + first + std::countr_zero(bits), by + row,
                                        1u, settings, target, fragments);
                    }
            }
        }
    }

    // The coverage mask of a fully covered block of columns × rows pixels.
    static std::uint64_t full_block_mask(int columns, int rows) {
        const std::uint64_t row_bits = (std::uint64_t(1) << columns) - 1;
        std::uint64_t mask = 0;
        for (int row = 0; row < rows; ++row) mask |= row_bits << (8 * row);
        return mask;
    }

    tbb::task_arena arena_;
    std::array<std::unique_ptr<AnyDrawMemory>, 33> memory_; // by varying count (≤ 32)
};

} // namespace brougham::raster
