#pragma once
// Steady-state frame timing for `brougham bench` and bench/: a loaded scene drawn again and
// again into one framebuffer, the way llvmpipe_ref times glClear + glDrawElements + glFinish.
//
// One frame = clear + draw every object + resolve (render_scene, then resolve_framebuffer).
// Mesh loading, the sRGB encode and writing an image are not part of a frame. The first frame
// is a warm-up (page faults on the framebuffer, thread-pool start) and is not reported.
// Timings are wall-clock and noisy on a shared machine: compare ratios measured in one run.

#include <vector>

#include "brougham/math/camera.hpp"
#include "brougham/raster/draw_stats.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"

namespace brougham {

// Milliseconds of one measured frame, by stage. `clear` is the part of render_scene that no
// draw stage accounts for (the framebuffer clear and per-draw set-up); `shadow` the whole
// shadow pass (every shadow map, its own stages included); `total` is the frame.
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
