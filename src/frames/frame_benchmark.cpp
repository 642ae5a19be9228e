#include "brougham/frames/frame_benchmark.hpp"

#include <algorithm>

#include "brougham/core/stopwatch.hpp"

namespace brougham {

namespace {

FrameTiming time_one_frame(const Scene& scene, const SceneAssets& assets, SceneRenderer& renderer,
                           Rgb8Image& bytes, raster::DrawStats& stats) {
    stats = raster::DrawStats{};
    Stopwatch frame;
    renderer.render(scene, assets, FrameBuffers{nullptr, nullptr, &bytes}, stats);
    const double total = frame.elapsed_ms();

    FrameTiming t;
    t.vertex = stats.ms_vertex;
    t.clip_setup = stats.ms_clip_setup;
    t.binning = stats.ms_binning;
    t.raster = stats.ms_raster;
    t.shadow = stats.ms_shadow;
    t.resolve = stats.ms_resolve;
    t.clear = std::max(
        0.0, total - (t.vertex + t.clip_setup + t.binning + t.raster + t.shadow + t.resolve));
    t.total = total;
    // Keep the resolved bytes observable so the resolve cannot be optimized away.
    if (bytes.width != scene.image.width) t.total = -1;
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
    // The bytes and the renderer's working memory are kept across frames, as a renderer
    // writing a sequence would keep them.
    Rgb8Image bytes;
    time_one_frame(scene, assets, renderer, bytes, result.last_stats); // warm-up
    result.frames.reserve(std::size_t(std::max(1, repeat)));
    for (int i = 0; i < std::max(1, repeat); ++i)
        result.frames.push_back(time_one_frame(scene, assets, renderer, bytes, result.last_stats));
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
