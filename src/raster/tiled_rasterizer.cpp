#include "brougham/raster/tiled_rasterizer.hpp"

#include <atomic>
#include <chrono>

#include "brougham/raster/resolve.hpp"

namespace brougham::raster {

namespace {

// A tile is shaded deferred when its triangles cover it more than this many times over, by the
// bins' estimate (TileBins::covered_pixels): deferring costs a second walk over each triangle
// and pays only where a pixel would otherwise be shaded several times.
constexpr double deferred_overdraw = 2.0;

} // namespace

TiledRasterizer::TiledRasterizer(int threads)
    : arena_(threads > 0 ? threads : tbb::this_task_arena::max_concurrency()) {}

TiledRasterizer::~TiledRasterizer() = default;

void TiledRasterizer::begin_frame(const FrameSpec& spec, const FrameOutputs& outputs) {
    if (frame_.open) throw std::logic_error("TiledRasterizer::begin_frame: a frame is open");
    size_outputs(spec, outputs);
    frame_.open = true;
    frame_.spec = spec;
    frame_.outputs = outputs;
    frame_.grid = TileGrid(spec.width, spec.height);
    frame_.from_framebuffer = false;
    frame_.ranges.clear();
    frame_.drawn.assign(std::size_t(frame_.grid.tile_count()), 0);
    frame_.nan_components = 0;
    frame_arena_.reset();
    arena_bytes_ = 0;
}

void TiledRasterizer::begin_frame(Framebuffer& fb) {
    FrameOutputs outputs;
    outputs.framebuffer = &fb;
    begin_frame({fb.width(), fb.height(), fb.samples()}, outputs);
    frame_.from_framebuffer = true;
}

void TiledRasterizer::end_frame(DrawStats& stats) {
    if (!frame_.open) throw std::logic_error("TiledRasterizer::end_frame: no frame begun");
    arena_.execute([&] { run_pass(true, stats); });
    finish_outputs(frame_.spec, frame_.outputs, frame_.nan_components);
    frame_.open = false;
}

void TiledRasterizer::run_pass(bool last, DrawStats& stats) {
    using Clock = std::chrono::steady_clock;
    Stopwatch timer;
    const FrameSpec& spec = frame_.spec;
    const FrameOutputs& outputs = frame_.outputs;
    // Without a framebuffer output to hold it, what the next pass needs goes into the carry.
    const bool carry = !last && !outputs.framebuffer;
    if (carry) carry_.prepare(spec);
    std::atomic<std::uint64_t> fragments{0};
    std::atomic<std::size_t> nans{0};
    std::atomic<std::int64_t> raster_ns{0}, resolve_ns{0};
    tbb::parallel_for(0, frame_.grid.tile_count(), [&](int tile) {
        const IeeeFloatScope ieee;
        const TileRect rect = frame_.grid.rect(tile);
        const bool first = !frame_.drawn[std::size_t(tile)];
        std::uint64_t triangles = 0;
        for (const RecordedRange& r : frame_.ranges)
            triangles += std::uint64_t(r.range->bins.end(tile) - r.range->bins.begin(tile));
        if (triangles == 0) {
            if (last && first && !frame_.from_framebuffer) resolve_background(spec, rect, outputs);
            return;
        }
        const Clock::time_point start = Clock::now();
        TileSamples& samples = tiles_.local();
        TileTask task{rect, samples.view(rect, spec)};
        const float* drawn_since = nullptr;
        if (outputs.framebuffer && (frame_.from_framebuffer || !first)) {
            TileSamples::load(task.target, rect, *outputs.framebuffer);
        } else if (first) {
            TileSamples::fill(task.target, rect, spec.background);
        } else {
            samples.load(task.target, rect, carry_);
            if (spec.samples == 1) drawn_since = samples.drawn_since();
        }
        // In recording order; at 1× each run of draws that never discard is shaded deferred
        // (raster/detail/tile_raster.hpp), a draw that may discard at once.
        task.winners = samples.winners();
        task.next_id = samples.take_ids(triangles);
        // Deferred only where pixels are covered many times over (any choice gives the same
        // bits).
        bool deferrable = spec.samples == 1;
        if (deferrable) {
            double covered = 0;
            for (const RecordedRange& r : frame_.ranges)
                covered += double(r.range->bins.covered_pixels(tile));
            const double pixels = double(rect.x1 - rect.x0 + 1) * double(rect.y1 - rect.y0 + 1);
            deferrable = covered > deferred_overdraw * pixels;
        }
        std::size_t run = 0; // the first range of the deferred run, or none
        bool running = false;
        std::uint32_t run_id = 0;
        const auto shade_run = [&](std::size_t end) {
            samples.won_spans().sort(task.winners, task.target, rect, run_id,
                                     task.next_id - run_id);
            task.won = &samples.won_spans();
            task.next_id = run_id;
            for (std::size_t i = run; i < end; ++i)
                frame_.ranges[i].draw->shade_pass(*frame_.ranges[i].range, tile, task);
            running = false;
        };
        for (std::size_t i = 0; i < frame_.ranges.size(); ++i) {
            const RecordedRange& r = frame_.ranges[i];
            if (r.range->bins.empty(tile)) continue;
            if (deferrable && !r.draw->discards()) {
                if (!running) running = true, run = i, run_id = task.next_id;
                r.draw->depth_pass(*r.range, tile, task);
                continue;
            }
            if (running) shade_run(i);
            r.draw->rasterize(*r.range, tile, task);
        }
        if (running) shade_run(frame_.ranges.size());
        const Clock::time_point rasterized = Clock::now();
        nans += resolve_tile(task.target, rect, outputs, drawn_since);
        if (carry) TileSamples::store(task.target, rect, carry_);
        frame_.drawn[std::size_t(tile)] = 1;
        fragments += task.fragments;
        raster_ns += (rasterized - start).count();
        resolve_ns += (Clock::now() - rasterized).count();
    });
    frame_.nan_components += nans;
    stats.fragments += fragments;
    // The pass's time, split between rasterizing and resolving as its tasks spent it.
    const double ms = timer.lap_ms();
    const double busy = double(raster_ns + resolve_ns);
    const double resolve_share = busy > 0 ? double(resolve_ns) / busy : 0.0;
    stats.ms_raster += ms * (1.0 - resolve_share);
    stats.ms_resolve += ms * resolve_share;
    frame_.ranges.clear();
    frame_arena_.reset();
    arena_bytes_ = 0;
}

} // namespace brougham::raster
