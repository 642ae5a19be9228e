#include "brougham/resolve.hpp"

#include <algorithm>
#include <bit>
#include <limits>

#include <emmintrin.h> // SSE2: part of the x86-64 baseline

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace brougham {

namespace {

// planar_depth with the camera's constants computed once. The same double operations in the
// same order as planar_depth, so the same bits.
struct PlanarDepth {
    bool orthographic;
    double n, f, f_plus_n, f_minus_n, two_f_n;

    explicit PlanarDepth(const Camera& camera)
        : orthographic(camera.projection == Projection::orthographic)
        , n(camera.near)
        , f(camera.far)
        , f_plus_n(f + n)
        , f_minus_n(f - n)
        , two_f_n(2.0 * f * n) {}

    double operator()(float window_z) const {
        const double ndc_z = 2.0 * double(window_z) - 1.0;
        if (orthographic) return 0.5 * (ndc_z * f_minus_n + f_plus_n);
        // Inverts glm::perspective's z row: ndc_z = (f + n)/(f − n) − 2fn / ((f − n)·d).
        return two_f_n / (f_plus_n - ndc_z * f_minus_n);
    }
};

// One float to memory without reading its cache line first (SSE2 movnti); the same bits.
void stream_store(float* target, float value) {
    _mm_stream_si32(reinterpret_cast<int*>(target), std::bit_cast<int>(value));
}

// Rows per parallel task: fixed, so the split never depends on the thread count (and each
// pixel is independent anyway).
constexpr int rows_per_band = 16;

void resolve_rows(const Framebuffer& fb, const PlanarDepth& planar, Image& out, int y0, int y1) {
    const std::size_t first = std::size_t(y0) * std::size_t(fb.width());
    const std::size_t last = std::size_t(y1) * std::size_t(fb.width());
    const glm::vec4* colors = fb.colors().data();
    const float* depths = fb.depths().data();
    constexpr float nothing = std::numeric_limits<float>::infinity();
    const int samples = fb.samples();
    if (samples == 1) {
        // Streaming stores (as in Framebuffer::clear): the image is written, not read, here.
        for (std::size_t p = first; p < last; ++p) {
            const bool drawn = depths[p] < 1.0f;
            // 0 + c, as the general mean computes it (−0 becomes +0, like every other sum).
            const glm::vec3 c = glm::vec3(0.0f) + glm::vec3(colors[p]);
            stream_store(&out.color[p].r, c.r);
            stream_store(&out.color[p].g, c.g);
            stream_store(&out.color[p].b, c.b);
            stream_store(&out.coverage[p], drawn ? 1.0f : 0.0f);
            stream_store(&out.depth[p], drawn ? float(planar(depths[p])) : nothing);
        }
        _mm_sfence();
        return;
    }
    const float inv_samples = 1.0f / float(samples);
    for (std::size_t p = first; p < last; ++p) {
        glm::vec3 sum(0.0f);
        int drawn = 0;
        float nearest = 1.0f;
        for (int s = 0; s < samples; ++s) {
            const std::size_t i = p * std::size_t(samples) + std::size_t(s);
            sum += glm::vec3(colors[i]);
            if (depths[i] < 1.0f) ++drawn;
            nearest = std::min(nearest, depths[i]);
        }
        out.color[p] = sum * inv_samples;
        out.coverage[p] = float(drawn) * inv_samples;
        out.depth[p] = drawn ? float(planar(nearest)) : nothing;
    }
}

} // namespace

double planar_depth(const Camera& camera, float window_z) {
    return PlanarDepth(camera)(window_z);
}

void resolve_framebuffer(const Framebuffer& fb, const Camera& camera, Image& out, int threads) {
    out.width = fb.width();
    out.height = fb.height();
    const std::size_t pixels = out.pixel_count();
    // resize keeps the buffers (and does not touch their values) when the size is unchanged.
    out.color.resize(pixels);
    out.coverage.resize(pixels);
    out.depth.resize(pixels);

    const PlanarDepth planar(camera);
    const int bands = (fb.height() + rows_per_band - 1) / rows_per_band;
    const auto band = [&](int b) {
        resolve_rows(fb, planar, out, b * rows_per_band,
                     std::min(fb.height(), (b + 1) * rows_per_band));
    };
    if (threads == 1) {
        for (int b = 0; b < bands; ++b) band(b);
    } else {
        tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
        arena.execute([&] { tbb::parallel_for(0, bands, band); });
    }
    const float aspect = float(fb.width()) / float(fb.height());
    out.world_to_camera = camera.camera_from_world();
    out.world_to_ndc = camera.clip_from_world(aspect);
}

Image resolve_framebuffer(const Framebuffer& fb, const Camera& camera) {
    Image image;
    resolve_framebuffer(fb, camera, image, 1);
    return image;
}

} // namespace brougham
