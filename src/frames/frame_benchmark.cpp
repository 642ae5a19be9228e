#include "brougham/frames/frame_benchmark.hpp"

#include <algorithm>

#include "brougham/core/stopwatch.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/resolve.hpp"

namespace brougham {

namespace {

FrameTiming time_one_frame(const Scene& scene, const SceneAssets& assets, SceneRenderer& renderer,
                           Framebuffer& fb, Image& image, raster::DrawStats& stats) {
    const RenderSettings& settings = renderer.settings();
    stats = raster::DrawStats{};
    Stopwatch frame, phase;
    renderer.render(scene, assets, fb, stats);
    const double draw = phase.lap_ms();
    // The resolve runs on the rasterizer's threads, into the Image of the previous frame.
    const int threads = settings.rasterizer == RasterizerKind::reference ? 1 : settings.threads;
    resolve_framebuffer(fb, scene.camera, image, threads);
    const double resolve = phase.lap_ms();
    const double total = frame.elapsed_ms();

    FrameTiming t;
    t.vertex = stats.ms_vertex;
    t.clip_setup = stats.ms_clip_setup;
    t.binning = stats.ms_binning;
    t.raster = stats.ms_raster;
    t.shadow = stats.ms_shadow;
    t.clear = std::max(0.0, draw - (t.vertex + t.clip_setup + t.binning + t.raster + t.shadow));
    t.resolve = resolve;
    t.total = total;
    // Keep the resolved image observable so the resolve cannot be optimized away.
    if (image.width != fb.width()) t.total = -1;
    return t;
}

} // namespace

FrameBenchmarkResult run_frame_benchmark(const Scene& scene, const SceneAssets& assets,
                                         const RenderSettings& settings, int repeat) {
    SceneRenderer renderer(settings);
    return run_frame_benchmark(scene, assets, renderer, repeat);
}

FrameBenchmarkResult run_frame_benchmark(const Scene& scene, const SceneAssets& assets,
                                         SceneRenderer& renderer, int repeat) {
    FrameBenchmarkResult result;
    // The framebuffer, the image and the renderer's working memory are kept across frames, as a
    // renderer writing a sequence would keep them.
    Framebuffer fb = make_framebuffer(scene);
    Image image;
    time_one_frame(scene, assets, renderer, fb, image, result.last_stats); // warm-up
    result.frames.reserve(std::size_t(std::max(1, repeat)));
    for (int i = 0; i < std::max(1, repeat); ++i)
        result.frames.push_back(
            time_one_frame(scene, assets, renderer, fb, image, result.last_stats));
    return result;
}

double median_ms(const std::vector<FrameTiming>& frames, double FrameTiming::*member) {
    if (frames.empty()) return 0;
    std::vector<double> v;
    v.reserve(frames.size());
    for (const FrameTiming& f : frames) v.push_back(f.*member);
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double min_ms(const std::vector<FrameTiming>& frames, double FrameTiming::*member) {
    double best = frames.empty() ? 0 : frames.front().*member;
    for (const FrameTiming& f : frames) best = std::min(best, f.*member);
    return best;
}

} // namespace brougham
