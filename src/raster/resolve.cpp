#include "brougham/raster/resolve.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <emmintrin.h> // SSE2: part of the x86-64 baseline

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "brougham/core/float_environment.hpp"
#include "brougham/image/srgb.hpp"

namespace brougham {

namespace {

// planar_depth with the camera's constants computed once. The same double operations in the
// same order as planar_depth, so the same bits.
struct PlanarDepth {
    bool orthographic = false;
    double n = 0, f = 1, f_plus_n = 1, f_minus_n = 1, two_f_n = 0;

    PlanarDepth() = default;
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

constexpr float nothing = std::numeric_limits<float>::infinity();

// One float to memory without reading its cache line first (SSE2 movnti); the same bits.
void stream_store(float* target, float value) {
    _mm_stream_si32(reinterpret_cast<int*>(target), std::bit_cast<int>(value));
}

bool aligned16(const void* p) {
    return reinterpret_cast<std::uintptr_t>(p) % 16 == 0;
}

// One pixel's resolved values.
struct PixelValues {
    glm::vec3 color;
    float coverage;
    float depth;
};

// At 1×: colour 0 + c (−0 becomes +0, like every other sum), coverage 1 where drawn, planar
// depth where drawn, else +inf.
PixelValues resolve_1x(const glm::vec4& color, float depth, const PlanarDepth& planar) {
    const bool drawn = depth < 1.0f;
    return {glm::vec3(0.0f) + glm::vec3(color), drawn ? 1.0f : 0.0f,
            drawn ? float(planar(depth)) : nothing};
}

// At `samples` > 1: the mean in sample order, the drawn fraction, the nearest sample's depth.
PixelValues resolve_samples(const glm::vec4* colors, const float* depths, int samples,
                            const PlanarDepth& planar) {
    const float inv_samples = 1.0f / float(samples);
    glm::vec3 sum(0.0f);
    int drawn = 0;
    float nearest = 1.0f;
    for (int s = 0; s < samples; ++s) {
        sum += glm::vec3(colors[s]);
        if (depths[s] < 1.0f) ++drawn;
        nearest = std::min(nearest, depths[s]);
    }
    return {sum * inv_samples, float(drawn) * inv_samples,
            drawn ? float(planar(nearest)) : nothing};
}

// Writes the image's pixel p with streaming stores (the image is written, not read, here).
void store_image_pixel(const PixelValues& v, Image& out, std::size_t p) {
    stream_store(&out.color[p].r, v.color.r);
    stream_store(&out.color[p].g, v.color.g);
    stream_store(&out.color[p].b, v.color.b);
    stream_store(&out.coverage[p], v.coverage);
    stream_store(&out.depth[p], v.depth);
}

// Image pixels [p, p + 4) of a 1× resolve with SSE from four consecutive samples: the colours
// are added to zero (the same IEEE adds as resolve_1x) and repacked as 12 RGB floats, three
// aligned streaming stores; coverage and depth one store each. Needs p % 4 == 0 and 16-byte
// aligned image buffers.
void store_image_quad_1x(const glm::vec4* colors, const float* depths, const PlanarDepth& planar,
                         Image& out, std::size_t p) {
    const __m128 zero = _mm_setzero_ps();
    const __m128 c0 = _mm_add_ps(zero, _mm_loadu_ps(&colors[0].x));
    const __m128 c1 = _mm_add_ps(zero, _mm_loadu_ps(&colors[1].x));
    const __m128 c2 = _mm_add_ps(zero, _mm_loadu_ps(&colors[2].x));
    const __m128 c3 = _mm_add_ps(zero, _mm_loadu_ps(&colors[3].x));
    // (r0 g0 b0 r1) (g1 b1 r2 g2) (b2 r3 g3 b3)
    const __m128 b0r1 = _mm_shuffle_ps(c0, c1, _MM_SHUFFLE(0, 0, 2, 2));
    const __m128 b2r3 = _mm_shuffle_ps(c2, c3, _MM_SHUFFLE(0, 0, 2, 2));
    float* rgb = &out.color[p].r;
    _mm_stream_ps(rgb, _mm_shuffle_ps(c0, b0r1, _MM_SHUFFLE(2, 0, 1, 0)));
    _mm_stream_ps(rgb + 4, _mm_shuffle_ps(c1, c2, _MM_SHUFFLE(1, 0, 2, 1)));
    _mm_stream_ps(rgb + 8, _mm_shuffle_ps(b2r3, c3, _MM_SHUFFLE(2, 1, 2, 0)));

    const __m128 d = _mm_loadu_ps(depths);
    const __m128 drawn = _mm_cmplt_ps(d, _mm_set1_ps(1.0f));
    _mm_stream_ps(&out.coverage[p], _mm_and_ps(drawn, _mm_set1_ps(1.0f)));
    float depth[4];
    for (int i = 0; i < 4; ++i) depth[i] = depths[i] < 1.0f ? float(planar(depths[i])) : nothing;
    _mm_stream_ps(&out.depth[p], _mm_loadu_ps(depth));
}

// The rgb8 bytes of one pixel; returns its NaN components (as encode_pixels counts them).
std::size_t store_rgb8_pixel(const glm::vec3& color, float scale, std::uint8_t* out) {
    std::size_t nans = 0;
    for (int c = 0; c < 3; ++c) {
        const float value = color[c] * scale;
        if (std::isnan(value)) ++nans;
        out[c] = encode_srgb(value);
    }
    return nans;
}

// What resolve_tile needs besides the samples.
struct Resolver {
    const raster::FrameOutputs& outputs;
    PlanarDepth planar;
    float scale; // 2^exposure for rgb8
    int width;   // the frame's

    explicit Resolver(const raster::FrameOutputs& o, int frame_width)
        : outputs(o)
        , planar(o.camera ? PlanarDepth(*o.camera) : PlanarDepth())
        , scale(exposure_scale(o.exposure))
        , width(frame_width) {}

    std::size_t out_index(int x, int y) const {
        return std::size_t(y) * std::size_t(width) + std::size_t(x);
    }
};

// Row y, pixels [x0, x1], of the image output at 1× from the samples starting at `in`.
void image_row_1x(const Resolver& r, const glm::vec4* colors, const float* depths, int x0, int x1,
                  int y) {
    Image& out = *r.outputs.image;
    const bool quads = sizeof(glm::vec3) == 12 && aligned16(out.color.data()) &&
                       aligned16(out.coverage.data()) && aligned16(out.depth.data());
    std::size_t p = r.out_index(x0, y);
    const std::size_t last = p + std::size_t(x1 - x0 + 1);
    std::size_t i = 0; // sample index relative to `in`
    for (; p < last && (!quads || p % 4 != 0); ++p, ++i)
        store_image_pixel(resolve_1x(colors[i], depths[i], r.planar), out, p);
    if (quads)
        for (; p + 4 <= last; p += 4, i += 4)
            store_image_quad_1x(colors + i, depths + i, r.planar, out, p);
    for (; p < last; ++p, ++i)
        store_image_pixel(resolve_1x(colors[i], depths[i], r.planar), out, p);
}

} // namespace

double planar_depth(const Camera& camera, float window_z) {
    return PlanarDepth(camera)(window_z);
}

namespace raster {

std::size_t resolve_tile(const RenderTarget& samples, const TileRect& rect,
                         const FrameOutputs& outputs, const float* drawn_since) {
    if (drawn_since && (samples.samples != 1 || outputs.framebuffer))
        throw std::logic_error("resolve_tile: drawn_since is for 1x frames without a framebuffer");
    const Resolver r(outputs, samples.width);
    const int n = samples.samples;
    const std::size_t columns = std::size_t(rect.x1 - rect.x0 + 1);
    std::size_t nans = 0;
    for (int y = rect.y0; y <= rect.y1; ++y) {
        const std::size_t in = samples.pixel(rect.x0, y); // first pixel of the row in `samples`
        const glm::vec4* colors = samples.colors + in * std::size_t(n);
        const float* depths = samples.depths + in * std::size_t(n);
        const std::size_t out = r.out_index(rect.x0, y);
        if (Framebuffer* fb = outputs.framebuffer; fb && fb->colors().data() != samples.colors) {
            const std::size_t count = columns * std::size_t(n), first = out * std::size_t(n);
            std::memcpy(fb->colors().data() + first, colors, count * sizeof(glm::vec4));
            std::memcpy(fb->depths().data() + first, depths, count * sizeof(float));
            std::memcpy(fb->object_ids().data() + first, samples.object_ids + in * std::size_t(n),
                        count * sizeof(std::uint32_t));
            std::memcpy(fb->overdraw().data() + out, samples.overdraw + in,
                        columns * sizeof(std::uint32_t));
        }
        if (outputs.depths && outputs.depths->data() != samples.depths) {
            float* target = outputs.depths->data() + out;
            if (!drawn_since) {
                std::memcpy(target, depths, columns * sizeof(float));
            } else {
                const float* since = drawn_since + in;
                for (std::size_t i = 0; i < columns; ++i)
                    if (depths[i] < since[i]) target[i] = depths[i];
            }
        }
        if (drawn_since) { // 1×: only the pixels drawn in this pass
            const float* since = drawn_since + in;
            for (std::size_t i = 0; i < columns; ++i) {
                if (!(depths[i] < since[i])) continue;
                const PixelValues v = resolve_1x(colors[i], depths[i], r.planar);
                if (outputs.image) {
                    outputs.image->color[out + i] = v.color;
                    outputs.image->coverage[out + i] = v.coverage;
                    outputs.image->depth[out + i] = v.depth;
                }
                if (outputs.rgb8)
                    nans += store_rgb8_pixel(v.color, r.scale,
                                             outputs.rgb8->bytes.data() + 3 * (out + i));
            }
            continue;
        }
        if (outputs.image) {
            if (n == 1) {
                image_row_1x(r, colors, depths, rect.x0, rect.x1, y);
            } else {
                for (std::size_t i = 0; i < columns; ++i)
                    store_image_pixel(resolve_samples(colors + i * std::size_t(n),
                                                      depths + i * std::size_t(n), n, r.planar),
                                      *outputs.image, out + i);
            }
        }
        if (outputs.rgb8) {
            std::uint8_t* bytes = outputs.rgb8->bytes.data() + 3 * out;
            if (n == 1) {
                nans += encode_srgb_rgba({colors, columns}, r.scale, {bytes, 3 * columns});
                continue;
            }
            for (std::size_t i = 0; i < columns; ++i) {
                const glm::vec3 color = resolve_samples(colors + i * std::size_t(n),
                                                        depths + i * std::size_t(n), n, r.planar)
                                            .color;
                nans += store_rgb8_pixel(color, r.scale, bytes + 3 * i);
            }
        }
    }
    if (outputs.image) _mm_sfence(); // streaming stores are weakly ordered: publish them
    return nans;
}

void resolve_background(const FrameSpec& spec, const TileRect& rect, const FrameOutputs& outputs) {
    // One pixel of background samples, resolved by resolve_tile's own functions.
    const int n = spec.samples;
    glm::vec4 colors[4];
    float depths[4];
    for (int s = 0; s < n; ++s) colors[s] = spec.background, depths[s] = 1.0f;
    const Resolver r(outputs, spec.width);
    const PixelValues v = n == 1 ? resolve_1x(colors[0], depths[0], r.planar)
                                 : resolve_samples(colors, depths, n, r.planar);
    std::uint8_t code[3] = {0, 0, 0};
    if (outputs.rgb8) store_rgb8_pixel(v.color, r.scale, code);
    const std::size_t columns = std::size_t(rect.x1 - rect.x0 + 1);
    // One row of the background's bytes, copied into each row of the rect.
    std::uint8_t row_bytes[3 * tile_size];
    const bool rgb8_rows = outputs.rgb8 && columns <= std::size_t(tile_size);
    if (rgb8_rows)
        for (std::size_t i = 0; i < columns; ++i)
            row_bytes[3 * i] = code[0], row_bytes[3 * i + 1] = code[1],
                          row_bytes[3 * i + 2] = code[2];
    for (int y = rect.y0; y <= rect.y1; ++y) {
        const std::size_t out = r.out_index(rect.x0, y);
        if (Framebuffer* fb = outputs.framebuffer) {
            const std::size_t first = out * std::size_t(n), count = columns * std::size_t(n);
            std::fill_n(fb->colors().data() + first, count, spec.background);
            std::fill_n(fb->depths().data() + first, count, 1.0f);
            std::fill_n(fb->object_ids().data() + first, count, std::uint32_t(0));
            std::fill_n(fb->overdraw().data() + out, columns, std::uint32_t(0));
        }
        if (outputs.depths) std::fill_n(outputs.depths->data() + out, columns, 1.0f);
        if (Image* image = outputs.image) {
            std::fill_n(image->color.data() + out, columns, v.color);
            std::fill_n(image->coverage.data() + out, columns, v.coverage);
            std::fill_n(image->depth.data() + out, columns, v.depth);
        }
        if (outputs.rgb8) {
            std::uint8_t* bytes = outputs.rgb8->bytes.data() + 3 * out;
            if (rgb8_rows) {
                std::memcpy(bytes, row_bytes, 3 * columns);
                continue;
            }
            for (std::size_t i = 0; i < columns; ++i)
                bytes[3 * i] = code[0], bytes[3 * i + 1] = code[1], bytes[3 * i + 2] = code[2];
        }
    }
}

namespace {

// Rows per parallel task: fixed, so the split never depends on the thread count (and each
// pixel is independent anyway).
constexpr int rows_per_band = 16;

} // namespace

std::size_t resolve_outputs(const Framebuffer& fb, const FrameOutputs& outputs, int threads) {
    // resolve_tile only reads through the view.
    const RenderTarget samples = RenderTarget::of(const_cast<Framebuffer&>(fb));
    const int bands = (fb.height() + rows_per_band - 1) / rows_per_band;
    std::atomic<std::size_t> nans{0};
    const auto band = [&](int b) {
        const IeeeFloatScope ieee;
        const TileRect rows{0, b * rows_per_band, fb.width() - 1,
                            std::min(fb.height(), (b + 1) * rows_per_band) - 1};
        nans += resolve_tile(samples, rows, outputs);
    };
    if (threads == 1) {
        for (int b = 0; b < bands; ++b) band(b);
    } else {
        tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
        arena.execute([&] { tbb::parallel_for(0, bands, band); });
    }
    return nans;
}

void size_outputs(const FrameSpec& spec, const FrameOutputs& outputs) {
    check_frame_size(spec.width, spec.height, spec.samples);
    const std::size_t pixels = std::size_t(spec.width) * std::size_t(spec.height);
    if (outputs.framebuffer && (outputs.framebuffer->width() != spec.width ||
                                outputs.framebuffer->height() != spec.height ||
                                outputs.framebuffer->samples() != spec.samples))
        throw std::invalid_argument("frame output: the framebuffer has another size");
    if (outputs.depths && spec.samples != 1)
        throw std::invalid_argument("frame output: depths are for 1-sample frames");
    if (outputs.image && !outputs.camera)
        throw std::invalid_argument("frame output: the image needs a camera");
    // resize keeps the buffers (and does not touch their values) when the size is unchanged.
    if (Image* image = outputs.image) {
        image->width = spec.width;
        image->height = spec.height;
        image->color.resize(pixels);
        image->coverage.resize(pixels);
        image->depth.resize(pixels);
    }
    if (Rgb8Image* rgb8 = outputs.rgb8) {
        rgb8->width = spec.width;
        rgb8->height = spec.height;
        rgb8->bytes.resize(3 * pixels);
        rgb8->nan_components = 0;
    }
    if (outputs.depths) outputs.depths->resize(pixels);
}

void finish_outputs(const FrameSpec& spec, const FrameOutputs& outputs,
                    std::size_t nan_components) {
    if (Image* image = outputs.image) {
        const float aspect = float(spec.width) / float(spec.height);
        image->world_to_camera = outputs.camera->camera_from_world();
        image->world_to_ndc = outputs.camera->clip_from_world(aspect);
    }
    if (outputs.rgb8) outputs.rgb8->nan_components = nan_components;
}

} // namespace raster

void resolve_framebuffer(const Framebuffer& fb, const Camera& camera, Image& out, int threads) {
    raster::FrameOutputs outputs;
    outputs.image = &out;
    outputs.camera = &camera;
    const raster::FrameSpec spec{fb.width(), fb.height(), fb.samples()};
    raster::size_outputs(spec, outputs);
    raster::resolve_outputs(fb, outputs, threads);
    raster::finish_outputs(spec, outputs, 0);
}

Image resolve_framebuffer(const Framebuffer& fb, const Camera& camera) {
    Image image;
    resolve_framebuffer(fb, camera, image, 1);
    return image;
}

} // namespace brougham
