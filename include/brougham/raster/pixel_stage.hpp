#pragma once
// Pixel stage: one triangle at one pixel whose covered samples are known.
//
//   count the fragment (overdraw) → depth test each covered sample (early, before shading) →
//   shade once at the pixel centre → write colour, depth and object id of the samples that
//   passed (nothing when the shader discards).
// Both rasterizers call this with the same coverage mask, so they write the same bits.
// shade_span_1x is the same stage for a span of adjacent pixels of one row at 1×, in three
// steps (depth test, shading, writes): depth, the depth test and the varyings are evaluated
// lane by lane with the very expressions of shade_pixel (so each lane gets the same bits), as
// FloatLanes (raster/float_lanes.hpp); a shader with a span form (SpanShader) then shades the
// span in one call, any other shader lane by lane.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <optional>

#include "brougham/raster/draw_call.hpp"
#include "brougham/raster/render_target.hpp"
#include "brougham/raster/sample_pattern.hpp"
#include "brougham/raster/shader.hpp"
#include "brougham/raster/triangle_setup.hpp"

namespace brougham::raster {

// Window position of sample s of pixel (x, y), in pixels.
inline float sample_x(int x, const FixedPoint2& offset) {
    return float(x) + float(offset.x) / float(subpixel_scale);
}
inline float sample_y(int y, const FixedPoint2& offset) {
    return float(y) + float(offset.y) / float(subpixel_scale);
}

// The triangle's depth at window point (x, y), clamped to the depth range.
template <int N>
float depth_at(const SetupTriangle<N>& tri, float x, float y) {
    const float depth = tri.depth.at_offset(x - tri.reference_x(), y - tri.reference_y());
    return std::min(std::max(depth, 0.0f), 1.0f);
}

// The varyings at the shading point, perspective-correct: (a/w plane) / (1/w plane). The
// offsets from the planes' shared reference point are formed once (Plane::at_offset). A
// component the shader does not read has the zero plane and comes out 0; it is still
// evaluated, since a branch per component costs more than the division.
template <class V, int N>
Fragment<V> interpolate_fragment(const SetupTriangle<N>& tri, float x, float y) {
    const float dx = x - tri.reference_x(), dy = y - tri.reference_y();
    const float inv_w = tri.inv_w.at_offset(dx, dy);
    Fragment<V> f = detail::FragmentFactory::make<V>({x, y}, tri.front_facing, tri.varyings.data(),
                                                     &tri.inv_w, inv_w);
    if constexpr (N > 0) {
        float values[N];
        for (int k = 0; k < N; ++k) values[k] = tri.varyings[k].at_offset(dx, dy) / inv_w;
        std::memcpy(&f.varyings, values, sizeof values);
    }
    return f;
}

// The shader's colour at shading point (x, y); nullopt when it discards.
template <Shader S, int N>
std::optional<glm::vec4> shade_at(const S& shader, const SetupTriangle<N>& tri, float x, float y) {
    using V = typename S::Varyings;
    const Fragment<V> fragment = interpolate_fragment<V>(tri, x, y);
    return shader.fragment(fragment); // a glm::vec4 converts: never discarded
}

// The early depth test of pixel (x, y) at every sample: returns the covered samples nearer
// than the target's, and each tested sample's depth in `depth`.
template <int N>
std::uint32_t test_sample_depths(const SetupTriangle<N>& tri, int x, int y, std::uint32_t covered,
                                 const RenderTarget& target, float (&depth)[4]) {
    const auto pattern = sample_pattern(target.samples);
    const std::size_t first_sample = target.pixel(x, y) * std::size_t(target.samples);
    std::uint32_t passed = 0;
    for (int s = 0; s < target.samples; ++s) {
        if (!(covered & (1u << s))) continue;
        depth[s] = depth_at(tri, sample_x(x, pattern[s]), sample_y(y, pattern[s]));
        if (depth[s] < target.depths[first_sample + s]) passed |= 1u << s;
    }
    return passed;
}

// Writes depth, colour and object id of pixel (x, y)'s samples in `passed`.
inline void write_samples(int x, int y, std::uint32_t passed, const float (&depth)[4],
                          const glm::vec4& color, std::uint32_t object_id,
                          const RenderTarget& target) {
    const std::size_t first_sample = target.pixel(x, y) * std::size_t(target.samples);
    for (int s = 0; s < target.samples; ++s) {
        if (!(passed & (1u << s))) continue;
        target.depths[first_sample + s] = depth[s];
        target.colors[first_sample + s] = color;
        target.object_ids[first_sample + s] = object_id;
    }
}

template <Shader S, int N>
void shade_pixel(const S& shader, const SetupTriangle<N>& tri, int x, int y, std::uint32_t covered,
                 const DrawSettings& settings, const RenderTarget& target,
                 std::uint64_t& fragments) {
    ++fragments;
    const std::size_t pixel = target.pixel(x, y);
    ++target.overdraw[pixel];

    // 1×: the one sample is the pixel centre, which is also the shading point —
    // sample_x(x, {128, 128}) is float(x) + 0.5f exactly — so test and shade there directly.
    if (target.samples == 1) {
        const float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
        const float depth = depth_at(tri, cx, cy);
        if (!(depth < target.depths[pixel])) return;
        std::optional<glm::vec4> color = shade_at(shader, tri, cx, cy);
        if (!color) return; // discarded: no depth, no colour
        target.depths[pixel] = depth;
        target.colors[pixel] = *color;
        target.object_ids[pixel] = settings.object_id;
        return;
    }

    // Early depth test, per covered sample.
    float depth[4];
    const std::uint32_t passed = test_sample_depths(tri, x, y, covered, target, depth);
    if (!passed) return;

    // Shade once, at the pixel centre.
    const std::optional<glm::vec4> color = shade_at(shader, tri, float(x) + 0.5f, float(y) + 0.5f);
    if (!color) return; // discarded: no depth, no colour
    write_samples(x, y, passed, depth, *color, settings.object_id, target);
}

// The three steps of shade_pixel at 1× for the span of W pixels (x0 + i, y), i in [0, W), whose
// bit i is set in a lane mask (W is the span width, raster/shader.hpp). Precondition: every
// lane's pixel lies in the storage the target views (lanes that are not covered are read,
// never written).

// The triangle's depth at the pixel centres of a span (the 1× sample and shading point),
// clamped to the depth range: lane i is depth_at(tri, x[i], y), with std::max and std::min's
// selects.
template <int N, int W>
FloatLanes<W> depth_lanes_at(const SetupTriangle<N>& tri, const FloatLanes<W>& x, float y) {
    const FloatLanes<W> depth = tri.depth.at_offset(x - tri.reference_x(), y - tri.reference_y());
    const FloatLanes<W> at_least_0 = select(depth < 0.0f, 0.0f, depth); // std::max(depth, 0)
    return select(1.0f < at_least_0, 1.0f, at_least_0);                 // std::min(…, 1)
}

// The pixel centres x0 + i + 0.5 of a span: float(x0 + i) + 0.5f, formed as (float(x0) + 0.5f)
// + float(i) from one broadcast. Every partial sum is a multiple of 0.5 below 2^23 (frames are
// at most max_image_side wide), so exact, and both forms give the same bits.
template <int W>
FloatLanes<W> span_centres(int x0) {
    return FloatLanes<W>(float(x0) + 0.5f) + FloatLanes<W>::lane_index();
}

// Step 1: counts the covered lanes' fragments and overdraw and tests their depth at the pixel
// centres; returns the covered lanes nearer than the target's depth, and every lane's depth.
template <int W, int N>
std::uint32_t test_span_depth_1x(const SetupTriangle<N>& tri, int x0, int y, std::uint32_t covered,
                                 const RenderTarget& target, std::uint64_t& fragments,
                                 FloatLanes<W>& depth) {
    const std::size_t first = target.pixel(x0, y);
    std::uint32_t count = 0; // a lane loop, not std::popcount: no POPCNT in the x86-64 baseline
    for (int i = 0; i < W; ++i) {
        const std::uint32_t lane = (covered >> i) & 1u;
        target.overdraw[first + std::size_t(i)] += lane;
        count += lane;
    }
    fragments += count;
    depth = depth_lanes_at(tri, span_centres<W>(x0), float(y) + 0.5f);
    return (depth < FloatLanes<W>::load(target.depths + first)).bits() & covered;
}

// Step 2: the shader's colours for the lanes `lanes` (not 0); out.kept says which it kept.
// The varyings the shader reads are evaluated in every lane as interpolate_fragment evaluates
// them for one; the others are 0 without their division (a span's divisions are a good part of
// its cost, and a component that is not read may hold anything).
template <int W, Shader S, int N>
void shade_span_lanes_1x(const S& shader, const SetupTriangle<N>& tri, int x0, int y,
                         std::uint32_t lanes, SpanColors<W>& out) {
    using V = typename S::Varyings;
    FragmentSpan<V, W> span;
    span.x = span_centres<W>(x0);
    span.y = float(y) + 0.5f;
    const FloatLanes<W> dx = span.x - tri.reference_x();
    const float dy = span.y - tri.reference_y();
    span.inv_w = tri.inv_w.at_offset(dx, dy);
    const VaryingMask read = varyings_read_by(shader);
    for (int k = 0; k < N; ++k)
        span.varyings[k] =
            (read >> k) & 1u ? tri.varyings[k].at_offset(dx, dy) / span.inv_w : FloatLanes<W>(0.0f);
    span.front_facing = tri.front_facing;
    span.lanes = lanes;
    span.varying_planes = tri.varyings.data();
    span.inv_w_plane = &tri.inv_w;
    if constexpr (SpanShader<S>) {
        shader.fragment_span(span, out);
        out.kept &= lanes;
    } else {
        shade_lanes_one_by_one(shader, span, out);
    }
}

// Step 3: writes the kept lanes' colours and the object id, and their depths when `depth` is
// given (the deferred shading of raster/detail/tile_raster.hpp writes depth in its first pass).
template <int W>
void write_span_1x(int x0, int y, const SpanColors<W>& out, const FloatLanes<W>* depth,
                   std::uint32_t object_id, const RenderTarget& target) {
    const std::size_t first = target.pixel(x0, y);
    if (out.kept == (1u << W) - 1) { // the whole span: straight stores
        if (depth) depth->store(target.depths + first);
        for (int i = 0; i < W; ++i) target.object_ids[first + std::size_t(i)] = object_id;
        for (int i = 0; i < W; ++i)
            target.colors[first + std::size_t(i)] = {out.r[i], out.g[i], out.b[i], out.a[i]};
        return;
    }
    for (std::uint32_t lanes = out.kept; lanes != 0; lanes &= lanes - 1) {
        const int i = std::countr_zero(lanes);
        const std::size_t pixel = first + std::size_t(i);
        if (depth) target.depths[pixel] = (*depth)[i];
        target.colors[pixel] = {out.r[i], out.g[i], out.b[i], out.a[i]};
        target.object_ids[pixel] = object_id;
    }
}

// shade_pixel at 1× for a span: the three steps in order.
template <int W, Shader S, int N>
void shade_span_1x(const S& shader, const SetupTriangle<N>& tri, int x0, int y,
                   std::uint32_t covered, const DrawSettings& settings, const RenderTarget& target,
                   std::uint64_t& fragments) {
    FloatLanes<W> depth;
    const std::uint32_t passed =
        test_span_depth_1x<W>(tri, x0, y, covered, target, fragments, depth);
    if (!passed) return;
    SpanColors<W> out;
    shade_span_lanes_1x<W>(shader, tri, x0, y, passed, out);
    write_span_1x(x0, y, out, &depth, settings.object_id, target);
}

} // namespace brougham::raster
