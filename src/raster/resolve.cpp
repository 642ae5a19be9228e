#include "brougham/raster/resolve.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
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

// One pixel of a 1× resolve, as the general mean computes it: colour 0 + c (−0 becomes +0,
// like every other sum), coverage 1 where drawn, planar depth where drawn, else +inf.
constexpr float nothing = std::numeric_limits<float>::infinity();

void resolve_pixel_1x(const glm::vec4* colors, const float* depths, const PlanarDepth& planar,
                      Image& out, std::size_t p) {
    const bool drawn = depths[p] < 1.0f;
    const glm::vec3 c = glm::vec3(0.0f) + glm::vec3(colors[p]);
    stream_store(&out.color[p].r, c.r);
    stream_store(&out.color[p].g, c.g);
    stream_store(&out.color[p].b, c.b);
    stream_store(&out.coverage[p], drawn ? 1.0f : 0.0f);
    stream_store(&out.depth[p], drawn ? float(planar(depths[p])) : nothing);
}

// Pixels [p, p + 4) of a 1× resolve with SSE: four RGBA colours are added to zero (the same
// IEEE adds as resolve_pixel_1x) and repacked as 12 RGB floats, three aligned streaming
// stores; coverage and depth one store each. Needs p % 4 == 0 and 16-byte aligned buffers.
void resolve_quad_1x(const glm::vec4* colors, const float* depths, const PlanarDepth& planar,
                     Image& out, std::size_t p) {
    const __m128 zero = _mm_setzero_ps();
    const __m128 c0 = _mm_add_ps(zero, _mm_loadu_ps(&colors[p].x));
    const __m128 c1 = _mm_add_ps(zero, _mm_loadu_ps(&colors[p + 1].x));
    const __m128 c2 = _mm_add_ps(zero, _mm_loadu_ps(&colors[p + 2].x));
    const __m128 c3 = _mm_add_ps(zero, _mm_loadu_ps(&colors[p + 3].x));
    // (r0 g0 b0 r1) (g1 b1 r2 g2) (b2 r3 g3 b3)
    const __m128 b0r1 = _mm_shuffle_ps(c0, c1, _MM_SHUFFLE(0, 0, 2, 2));
    const __m128 b2r3 = _mm_shuffle_ps(c2, c3, _MM_SHUFFLE(0, 0, 2, 2));
    float* rgb = &out.color[p].r;
    _mm_stream_ps(rgb, _mm_shuffle_ps(c0, b0r1, _MM_SHUFFLE(2, 0, 1, 0)));
    _mm_stream_ps(rgb + 4, _mm_shuffle_ps(c1, c2, _MM_SHUFFLE(1, 0, 2, 1)));
    _mm_stream_ps(rgb + 8, _mm_shuffle_ps(b2r3, c3, _MM_SHUFFLE(2, 1, 2, 0)));

    const __m128 d = _mm_loadu_ps(depths + p);
    const __m128 drawn = _mm_cmplt_ps(d, _mm_set1_ps(1.0f));
    _mm_stream_ps(&out.coverage[p], _mm_and_ps(drawn, _mm_set1_ps(1.0f)));
    float depth[4];
    for (int i = 0; i < 4; ++i)
        depth[i] =
            depths[p + std::size_t(i)] < 1.0f ? float(planar(depths[p + std::size_t(i)])) : nothing;
    _mm_stream_ps(&out.depth[p], _mm_loadu_ps(depth));
}

bool aligned16(const void* p) {
    return reinterpret_cast<std::uintptr_t>(p) % 16 == 0;
}

// Rows per parallel task: fixed, so the split never depends on the thread count (and each
// pixel is independent anyway).
constexpr int rows_per_band = 16;

void resolve_rows(const Framebuffer& fb, const PlanarDepth& planar, Image& out, int y0, int y1) {
    const std::size_t first = std::size_t(y0) * std::size_t(fb.width());
    const std::size_t last = std::size_t(y1) * std::size_t(fb.width());
    const glm::vec4* colors = fb.colors().data();
    const float* depths = fb.depths().data();
    const int samples = fb.samples();
    if (samples == 1) {
        // Streaming stores (as in Framebuffer::clear): the image is written, not read, here.
        // The glm::vec3 array is 12 floats per 4 pixels, so quads start at multiples of 4.
        const bool quads = sizeof(glm::vec3) == 12 && aligned16(out.color.data()) &&
                           aligned16(out.coverage.data()) && aligned16(out.depth.data());
        std::size_t p = first;
        for (; p < last && (!quads || p % 4 != 0); ++p)
            resolve_pixel_1x(colors, depths, planar, out, p);
        if (quads)
            for (; p + 4 <= last; p += 4) resolve_quad_1x(colors, depths, planar, out, p);
        for (; p < last; ++p) resolve_pixel_1x(colors, depths, planar, out, p);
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
