#pragma once
// Steady-state frame timing for `brougham bench` and bench/: a loaded scene drawn again and
// again into one framebuffer, the way llvmpipe_ref times glClear + glDrawElements + glFinish.
//
// One frame = every object drawn from the background and resolved into the 8-bit sRGB bytes a
// PNG of it holds (SceneRenderer::render into an Rgb8Image), as llvmpipe_ref's frame ends in
// its 8-bit colour buffer. Mesh loading, PNG compression and writing a file are not part of a
// frame. The first frame is a warm-up (page faults, thread-pool start) and is not reported.
// Timings are wall-clock and noisy on a shared machine: compare ratios measured in one run.

#include <vector>

#include "brougham/math/camera.hpp"
#include "brougham/raster/draw_stats.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"

namespace brougham {

// Milliseconds of one measured frame, by stage. `clear` is the part of the frame that no stage
// accounts for (starting the frame and each draw); `shadow` the whole shadow pass (every
// shadow map, its own stages included); `resolve` the tiles' resolve into the bytes; `total`
// is the frame.
struct FrameTiming {
    double total = 0, clear = 0, vertex = 0, clip_setup = 0, binning = 0, raster = 0, shadow = 0,
           resolve = 0;
};

struct FrameBenchmarkResult {
    std::vector<FrameTiming> frames; // the measured frames, in order (warm-up excluded)
    raster::DrawStats last_stats;    // the counts of the last frame
};

// Draws `repeat` (≥ 1) measured frames after one warm-up frame, with a renderer of its own
// (the built-in shaders) or with `renderer` (its settings and its shaders).
FrameBenchmarkResult run_frame_benchmark(const Scene& scene, const SceneAssets& assets,
                                         const RenderSettings& settings, int repeat);
FrameBenchmarkResult run_frame_benchmark(const Scene& scene, const SceneAssets& assets,
                                         SceneRenderer& renderer, int repeat);

// The median (mean of the middle two for an even count) of `member` over the frames.
double median_ms(const std::vector<FrameTiming>& frames, double FrameTiming::*member);
double min_ms(const std::vector<FrameTiming>& frames, double FrameTiming::*member);

} // namespace brougham
