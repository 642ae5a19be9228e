#pragma once
// Hooks into the reference rasterizer for the course's exercises (exercises/README.md): a
// student's function stands where brougham's own would, in the reference rasterizer only (the
// tiled one always runs the library's own). They are plain function pointers passed in with
// the rasterizer, ReferenceRasterizer(hooks); a null hook means brougham's own.
//
//   coverage (exercise 2): edge_function and is_top_left, set together. A sample p is inside
//     when for each of the three edges a → b of the triangle (its vertices clockwise on screen,
//     y down, so the inside has E > 0) E = edge_function(a, b, p) > 0, or E = 0 and
//     is_top_left(a, b). brougham's own: EdgeFunction::from(a, b).at(p) and its bias of 0
//     (edge_function.hpp), whose `E + bias >= 0` is that same test.
//   interpolation (exercise 3): perspective_correct gives each varying the shader reads at the
//     shading point from the triangle's screen-space weights there, its vertices' clip-space w
//     and their values. brougham's own: the planes of value/w and 1/w (pixel_stage.hpp), whose
//     textbook form is interpolate_perspective below.
// The weights are exact: each is an edge function at the shading point (an integer in
// sub-pixel units) over their sum. The vertices' w and values are read back from the set-up
// planes at the snapped vertices, in double. Depth and the depth test stay the planes';
// Fragment::gradient combines the planes with the hook's value, so a texture's mip level is
// right when the hook is.

#include <array>
#include <cstdint>
#include <cstring>
#include <optional>

#include "brougham/raster/draw_call.hpp"
#include "brougham/raster/draw_stats.hpp"
#include "brougham/raster/fixed_point.hpp"
#include "brougham/raster/pixel_stage.hpp"
#include "brougham/raster/render_target.hpp"
#include "brougham/raster/shader.hpp"
#include "brougham/raster/triangle_setup.hpp"

namespace brougham::raster {

struct ReferenceRasterHooks {
    // E(p) for the directed edge a → b, in sub-pixel units (edge_function.hpp).
    std::int64_t (*edge_function)(FixedPoint2 a, FixedPoint2 b, FixedPoint2 p) = nullptr;
    // Whether the edge a → b of a clockwise (on screen, y down) triangle owns the samples on it.
    bool (*is_top_left)(FixedPoint2 a, FixedPoint2 b) = nullptr;
    // A varying at a point from the screen-space weights (λ0, λ1, λ2) of the triangle's
    // vertices there (linear in screen space, summing to 1), each vertex's clip-space w (> 0)
    // and each vertex's value.
    float (*perspective_correct)(const std::array<float, 3>& screen_weights,
                                 const std::array<float, 3>& clip_w,
                                 const std::array<float, 3>& values) = nullptr;

    bool hooks_coverage() const { return edge_function && is_top_left; }
    bool any() const { return edge_function || is_top_left || perspective_correct; }
};

// The textbook perspective-correct interpolation: value/w and 1/w are linear in screen space,
// so the value is (Σ λi · vi / wi) / (Σ λi / wi). The planes of pixel_stage.hpp compute the
// same quantity, fitted once per triangle; this form is what exercise 3 asks for.
inline float interpolate_perspective(const std::array<float, 3>& screen_weights,
                                     const std::array<float, 3>& clip_w,
                                     const std::array<float, 3>& values) {
    float over_w = 0, inv_w = 0;
    for (int i = 0; i < 3; ++i) {
        over_w += screen_weights[i] * (values[i] / clip_w[i]);
        inv_w += screen_weights[i] * (1.0f / clip_w[i]);
    }
    return over_w / inv_w;
}

namespace detail {

// A triangle's vertices as the interpolation hook sees them: clip w and each varying.
template <int N>
struct HookVertices {
    std::array<float, 3> clip_w{};
    std::array<std::array<float, 3>, N> values{};
};

// Reads the vertices' 1/w and value/w back from the planes at the snapped vertices.
template <int N>
HookVertices<N> hook_vertices(const SetupTriangle<N>& tri, VaryingMask read) {
    HookVertices<N> out;
    const auto at = [&](const Plane& p, int i) {
        const double dx = double(tri.vertices[i].x) / double(subpixel_scale) - tri.reference_x();
        const double dy = double(tri.vertices[i].y) / double(subpixel_scale) - tri.reference_y();
        return double(p.a) * dx + double(p.b) * dy + double(p.c);
    };
    for (int i = 0; i < 3; ++i) {
        const double inv_w = at(tri.inv_w, i);
        out.clip_w[i] = float(1.0 / inv_w);
        for (int k = 0; k < N; ++k)
            out.values[k][i] =
                (read & (VaryingMask(1) << k)) ? float(at(tri.varyings[k], i) / inv_w) : 0.0f;
    }
    return out;
}

} // namespace detail

// The pixel stage of shade_pixel (pixel_stage.hpp) with the varyings from the interpolation
// hook: count the fragment, depth-test each covered sample, shade once at the pixel centre,
// write the samples that passed.
template <Shader S, int N>
void shade_pixel_with_hook(const ReferenceRasterHooks& hooks, const S& shader,
                           const SetupTriangle<N>& tri, const detail::HookVertices<N>& vertices,
                           VaryingMask read, int x, int y, std::uint32_t covered,
                           const DrawSettings& settings, const RenderTarget& target,
                           std::uint64_t& fragments) {
    ++fragments;
    ++target.overdraw[target.pixel(x, y)];
    float depth[4];
    const std::uint32_t passed = test_sample_depths(tri, x, y, covered, target, depth);
    if (!passed) return;

    // The shading point, the pixel centre, in sub-pixel units and in pixels.
    const std::int64_t px = std::int64_t(x) * subpixel_scale + half_pixel;
    const std::int64_t py = std::int64_t(y) * subpixel_scale + half_pixel;
    const float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
    // edges[i] is opposite vertices[i]: E_i(p) is twice the area of the triangle p makes with
    // the other two vertices, so E_i / ΣE is vertex i's weight.
    std::array<std::int64_t, 3> e;
    for (int i = 0; i < 3; ++i) e[i] = tri.edges[i].at(px, py);
    const double sum = double(e[0] + e[1] + e[2]);
    const std::array<float, 3> weights{float(double(e[0]) / sum), float(double(e[1]) / sum),
                                       float(double(e[2]) / sum)};
    using V = typename S::Varyings;
    Fragment<V> f = detail::FragmentFactory::make<V>(
        {cx, cy}, tri.front_facing, tri.varyings.data(), &tri.inv_w,
        tri.inv_w.at_offset(cx - tri.reference_x(), cy - tri.reference_y()));
    if constexpr (N > 0) {
        float values[N];
        for (int k = 0; k < N; ++k)
            values[k] =
                (read & (VaryingMask(1) << k))
                    ? hooks.perspective_correct(weights, vertices.clip_w, vertices.values[k])
                    : 0.0f;
        std::memcpy(&f.varyings, values, sizeof values);
    }
    const std::optional<glm::vec4> color = shader.fragment(f);
    if (!color) return; // discarded: no depth, no colour
    write_samples(x, y, passed, depth, *color, settings.object_id, target);
}

// The reference rasterizer's raster and pixel stages for one set-up triangle with `hooks`:
// every sample of the pixel box in scanline order, covered as the coverage hooks say (else as
// SetupTriangle::covers), shaded through the interpolation hook (else shade_pixel).
template <Shader S, int N>
void rasterize_with_hooks(const ReferenceRasterHooks& hooks, const S& shader,
                          const SetupTriangle<N>& tri, const DrawSettings& settings,
                          const RenderTarget& target, DrawStats& stats) {
    std::array<FixedPoint2, 3> from, to;
    std::array<bool, 3> top_left{};
    if (hooks.hooks_coverage())
        for (int i = 0; i < 3; ++i) {
            from[i] = tri.vertices[(i + 1) % 3];
            to[i] = tri.vertices[(i + 2) % 3];
            top_left[i] = hooks.is_top_left(from[i], to[i]);
        }
    const auto covers = [&](FixedPoint2 p) {
        if (!hooks.hooks_coverage()) return tri.covers(p.x, p.y);
        for (int i = 0; i < 3; ++i) {
            const std::int64_t e = hooks.edge_function(from[i], to[i], p);
            if (!(e > 0 || (e == 0 && top_left[i]))) return false;
        }
        return true;
    };
    const VaryingMask read = varyings_read_by(shader);
    std::optional<detail::HookVertices<N>> vertices;
    if (hooks.perspective_correct) vertices = detail::hook_vertices(tri, read);
    const auto pattern = sample_pattern(target.samples);
    for (int y = tri.min_y; y <= tri.max_y; ++y)
        for (int x = tri.min_x; x <= tri.max_x; ++x) {
            std::uint32_t mask = 0;
            for (int s = 0; s < target.samples; ++s)
                if (covers({std::int64_t(x) * subpixel_scale + pattern[s].x,
                            std::int64_t(y) * subpixel_scale + pattern[s].y}))
                    mask |= 1u << s;
            if (!mask) continue;
            if (vertices)
                shade_pixel_with_hook(hooks, shader, tri, *vertices, read, x, y, mask, settings,
                                      target, stats.fragments);
            else
                shade_pixel(shader, tri, x, y, mask, settings, target, stats.fragments);
        }
}

} // namespace brougham::raster
