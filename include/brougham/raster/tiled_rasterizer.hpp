#pragma once
// The tiled rasterizer: the production path, bit-identical to the reference rasterizer.
//
// A frame is recorded first and rasterized tile by tile afterwards:
//   begin_frame     the frame's size, background and outputs (raster/frame_outputs.hpp)
//   draw            per draw, each stage parallel and each writing its own slots, so the result
//                   never depends on timing or on the thread count:
//     vertex stage    vertex chunks in parallel                            (vertex_stage.hpp);
//                     none for a mesh whose vertices each serve one triangle in index order,
//                     whose vertices the primitive stage shades as it assembles each triangle
//     primitive stage fixed triangle ranges in parallel, each keeping its own set-up triangles
//                     in submission order, packed     (primitive_stage.hpp, packed_triangle.hpp)
//     binning         per range, the ids of its triangles into 64×64-pixel tiles
//                   — all of it recorded, with the shader, into the frame's arena
//                   (raster/detail/frame_arena.hpp);
//   end_frame       a pass: tiles in parallel, one task per tile. The task starts from the
//                   background in storage of its own sized for the cache
//                   (raster/detail/tile_samples.hpp), walks every recorded range of every draw
//                   in recording order (= submission order: ranges are concatenated in the order
//                   they were recorded, never by thread), rasterizes each binned triangle
//                   (raster/detail/tile_raster.hpp: 8×8 blocks rejected or accepted whole,
//                   partial ones tested sample by sample, the pixel stage of pixel_stage.hpp),
//                   and resolves the tile straight into the outputs (raster/resolve.hpp). A
//                   tile that no triangle touches gets the background's resolved values
//                   without any sample storage.
// When recording a batch of ranges would take the arena over arena_budget, the frame runs a
// pass first and carries each sample's depth (and at 4× its colour) to the next pass
// (FrameCarry); the arena's memory is then reused. Large draws go through the primitive stage
// in batches of ranges_per_batch ranges for the same reason.
// The rasterizer keeps its working memory (clip vertices, the arena, tile storage) between
// draws and frames, so a frame does not fault tens of MB of fresh pages in again: where a page
// fault costs microseconds (a VM), the faults would outweigh the vertex and set-up stages' own
// work (bench/RESULTS.md, "Figures moved out of the code"). One frame at a time per rasterizer;
// whatever a recorded shader points to (textures, shadow maps) must live until end_frame.
// The same set-up triangles (unpacked field for field) reach each pixel in the same order with
// the same coverage masks as in the reference rasterizer, and the pixel stage is shared code:
// hence the same bits.

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "brougham/assets/mesh.hpp"
#include "brougham/core/float_environment.hpp"
#include "brougham/core/stopwatch.hpp"
#include "brougham/raster/detail/frame_arena.hpp"
#include "brougham/raster/detail/packed_triangle.hpp"
#include "brougham/raster/detail/tier_loops.hpp"
#include "brougham/raster/detail/tile_grid.hpp"
#include "brougham/raster/detail/tile_raster.hpp"
#include "brougham/raster/detail/tile_samples.hpp"
#include "brougham/raster/draw_call.hpp"
#include "brougham/raster/draw_stats.hpp"
#include "brougham/raster/frame_outputs.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/primitive_stage.hpp"
#include "brougham/raster/vertex_stage.hpp"

namespace brougham::raster {

// A draw as the frame records it: the shader and settings, the layout of its packed triangles,
// and its loops compiled for the instruction-set tier in use when it is recorded
// (raster/detail/tier_loops.hpp).
template <Shader S, int N>
class DrawRecord final : public RecordedDraw {
public:
    DrawRecord(const S& shader, const DrawSettings& settings, const detail::PackedLayout& layout,
               const detail::TierLoops<S, N>& loops)
        : RecordedDraw(may_discard(shader))
        , shader_(shader)
        , settings_(settings)
        , layout_(layout)
        , loops_(loops) {}

    void rasterize(const RangeRecord& range, int tile, TileTask& task) const override {
        loops_.rasterize(shader_, settings_, binned(range, tile), task);
    }
    void depth_pass(const RangeRecord& range, int tile, TileTask& task) const override {
        SetupTriangle<N> tri{}; // the first pass reads no varying plane
        for (const std::uint32_t* t = range.bins.begin(tile); t != range.bins.end(tile); ++t) {
            detail::unpack_geometry(range.record(*t), tri);
            detail::depth_in_tile_1x(tri, task.next_id++, task.rect, task.target, task.winners,
                                     task.fragments);
        }
    }
    void shade_pass(const RangeRecord& range, int tile, TileTask& task) const override {
        loops_.shade_won(shader_, settings_, binned(range, tile), task);
    }

private:
    detail::BinnedTriangles binned(const RangeRecord& range, int tile) const {
        return {&range, &layout_, range.bins.begin(tile), range.bins.end(tile)};
    }

    S shader_;
    DrawSettings settings_;
    detail::PackedLayout layout_;
    detail::TierLoops<S, N> loops_;
};

class TiledRasterizer {
public:
    // Triangles per primitive-stage range and vertices per vertex-stage chunk. Fixed sizes (not
    // derived from the thread count) keep the work split, and so the output, the same anywhere.
    static constexpr std::size_t triangles_per_range = 4096;
    static constexpr std::size_t vertices_per_chunk = 4096;
    static constexpr int block_size = coverage_block;   // pixels per side of a coverage block
    static constexpr std::size_t ranges_per_batch = 16; // 65,536 triangles per batch
    // What a frame records before it runs a pass: enough for every scene of a few hundred
    // thousand triangles in one pass, and a bound on the memory of any scene.
    static constexpr std::size_t arena_budget = std::size_t(64) << 20;

    // threads ≤ 0: the hardware thread count.
    explicit TiledRasterizer(int threads = 0);
    ~TiledRasterizer();

    int threads() const { return arena_.max_concurrency(); }

    // Starts a frame of spec's size whose pixels start as its background and end in
    // `outputs` (each given output sized by size_outputs).
    void begin_frame(const FrameSpec& spec, const FrameOutputs& outputs);
    // Starts a frame that continues the image in `fb` and ends in it.
    void begin_frame(Framebuffer& fb);
    // Records a draw into the open frame; stats of its stages accumulate into `stats` (a pass
    // it runs when the arena is full counts there too).
    template <Shader S>
    void draw(const Mesh& mesh, const S& shader, const DrawSettings& settings, DrawStats& stats) {
        constexpr int N = varying_count<typename S::Varyings>;
        if (!frame_.open) throw std::logic_error("TiledRasterizer::draw: no frame begun");
        arena_.execute([&] { record<S, N>(mesh, shader, settings, stats); });
    }
    // Rasterizes what is recorded and resolves every tile into the outputs.
    void end_frame(DrawStats& stats);

    // One draw into `fb` as it is: a frame of its own that starts from and ends in `fb`.
    template <Shader S>
    void draw(const Mesh& mesh, const S& shader, const DrawSettings& settings, Framebuffer& fb,
              DrawStats& stats) {
        begin_frame(fb);
        draw(mesh, shader, settings, stats);
        end_frame(stats);
    }

private:
    // A draw's clip vertices, kept for the next draw with the same varying count.
    struct AnyVertices {
        virtual ~AnyVertices() = default;
    };
    template <int N>
    struct Vertices final : AnyVertices {
        std::vector<ClipVertex<N>> vertices;
    };

    template <int N>
    std::vector<ClipVertex<N>>& vertices_for() {
        std::unique_ptr<AnyVertices>& slot = vertices_[N];
        if (!slot) slot = std::make_unique<Vertices<N>>();
        return static_cast<Vertices<N>&>(*slot).vertices;
    }

    template <Shader S, int N>
    void record(const Mesh& mesh, const S& shader, const DrawSettings& settings, DrawStats& stats) {
        Stopwatch timer;
        const detail::TierLoops<S, N> loops =
            detail::tier_loops_for<S, N>(detail::span_tier_in_use());
        // A mesh whose vertices each serve one triangle has them shaded as the primitive stage
        // assembles its triangles; any other runs the vertex stage first, once per vertex.
        const bool shade_in_assembly = vertices_in_index_order(mesh);
        std::vector<ClipVertex<N>>& vertices = vertices_for<N>(); // every slot is written below
        if (!shade_in_assembly) {
            const std::size_t vertex_count = mesh.vertex_count();
            vertices.resize(vertex_count);
            tbb::parallel_for(
                std::size_t(0), (vertex_count + vertices_per_chunk - 1) / vertices_per_chunk,
                [&](std::size_t chunk) {
                    const IeeeFloatScope ieee;
                    const std::size_t begin = chunk * vertices_per_chunk;
                    const std::size_t end = std::min(vertex_count, begin + vertices_per_chunk);
                    loops.shade_vertices(shader, mesh, begin, end, vertices.data());
                });
        }
        stats.ms_vertex += timer.lap_ms();

        const Viewport viewport{frame_.spec.width, frame_.spec.height};
        // The draw's triangles [draw_first, draw_last), split into fixed ranges from its start.
        const DrawSettings::TriangleRange drawn = settings.triangles_of(mesh.triangle_count());
        const std::size_t draw_first = drawn.first, draw_last = drawn.last;
        const std::size_t range_count =
            (draw_last - draw_first + triangles_per_range - 1) / triangles_per_range;
        const VaryingMask fit = varyings_read_by(shader);
        const detail::PackedLayout layout = detail::PackedLayout::of(fit, N);
        const RecordedDraw* record = nullptr; // made again after a pass, which frees it
        for (std::size_t batch = 0; batch < range_count; batch += ranges_per_batch) {
            const std::size_t batch_ranges = std::min(ranges_per_batch, range_count - batch);
            if (!frame_.ranges.empty() &&
                arena_bytes_ + batch_ranges * triangles_per_range * layout.bytes > arena_budget) {
                run_pass(false, stats);
                record = nullptr;
                timer.lap_ms();
            }
            if (!record)
                record = &frame_arena_.make<DrawRecord<S, N>>(shader, settings, layout, loops);
            std::array<RangeRecord*, ranges_per_batch> ranges{};
            for (std::size_t r = 0; r < batch_ranges; ++r) ranges[r] = &frame_arena_.next_range();
            tbb::parallel_for(std::size_t(0), batch_ranges, [&](std::size_t r) {
                const IeeeFloatScope ieee;
                const std::size_t first = draw_first + (batch + r) * triangles_per_range;
                const std::size_t last = std::min(draw_last, first + triangles_per_range);
                loops.set_up({shader, mesh, shade_in_assembly ? nullptr : vertices.data(), first,
                              last, viewport, settings, fit, layout},
                             *ranges[r]);
            });
            for (std::size_t r = 0; r < batch_ranges; ++r) stats += ranges[r]->stats;
            stats.ms_clip_setup += timer.lap_ms();

            tbb::parallel_for(std::size_t(0), batch_ranges, [&](std::size_t r) {
                const IeeeFloatScope ieee;
                RangeRecord& range = *ranges[r];
                range.bins.build(frame_.grid, range.size(), [&](std::uint32_t t, auto&& box) {
                    const detail::PackedHead head = detail::packed_head(range.record(t));
                    box(head.min_x, head.min_y, head.max_x, head.max_y, detail::box_fill(head));
                });
            });
            for (std::size_t r = 0; r < batch_ranges; ++r) {
                frame_.ranges.push_back({record, ranges[r]});
                arena_bytes_ += ranges[r]->bytes();
            }
            stats.ms_binning += timer.lap_ms();
        }
    }

    // Rasterizes every tile the recorded ranges reach (and, in the last pass, resolves the
    // background of every tile no pass reached), then frees the arena.
    void run_pass(bool last, DrawStats& stats);

    struct RecordedRange {
        const RecordedDraw* draw;
        const RangeRecord* range;
    };

    struct Frame {
        bool open = false;
        FrameSpec spec;
        FrameOutputs outputs;
        TileGrid grid{1, 1};
        bool from_framebuffer = false;     // tiles start from outputs.framebuffer's samples
        std::vector<RecordedRange> ranges; // in recording order
        std::vector<std::uint8_t> drawn;   // per tile: rasterized by an earlier pass
        std::size_t nan_components = 0;
    };

    tbb::task_arena arena_;
    Frame frame_;
    FrameArena frame_arena_;
    std::size_t arena_bytes_ = 0; // what frame_arena_ holds for the recorded ranges
    FrameCarry carry_;
    tbb::enumerable_thread_specific<TileSamples> tiles_;
    std::array<std::unique_ptr<AnyVertices>, 33> vertices_; // by varying count (≤ 32)
};

} // namespace brougham::raster
