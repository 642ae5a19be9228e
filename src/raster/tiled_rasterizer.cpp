#include "brougham/raster/tiled_rasterizer.hpp"

#include <atomic>
#include <chrono>

#include "brougham/raster/resolve.hpp"

namespace brougham::raster {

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
        const TileRect rect = frame_.grid.rect(tile);
        const bool first = !frame_.drawn[std::size_t(tile)];
        bool reached = false;
        for (const RecordedRange& r : frame_.ranges)
            if (!r.range->bins.empty(tile)) {
                reached = true;
                break;
            }
        if (!reached) {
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
        for (const RecordedRange& r : frame_.ranges) r.draw->rasterize(*r.range, tile, task);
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
