#pragma once
// Triangle setup: clip space → a triangle ready to rasterize.
//
//  1. divide by w and map to the viewport: x right, y down, pixel (i, j) covers
//     [i, i+1) × [j, j+1) and its sample point is the centre (i + 0.5, j + 0.5);
//  2. snap x and y to 1/256 px, rounding to nearest;
//  3. compute the signed area from the snapped integers; zero area is dropped;
//  4. cull on the sign of that area: counter-clockwise in y-up NDC is the front (the OBJ
//     convention), i.e. a negative area in y-down window space; a mirroring object transform
//     (det < 0) flips the sense;
//  5. order the vertices clockwise on screen (positive area), build the three edge functions
//     with the top-left rule (raster/edge_function.hpp) and the pixel bounding box;
//  6. build planes for depth z/w, for 1/w and for each varying/w the shader reads
//     (raster/plane.hpp, varyings_read_by in raster/shader.hpp); an unread one is the zero plane.
// Planes are fitted in double to the snapped positions and stored as float.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "brougham/raster/clip_vertex.hpp"
#include "brougham/raster/draw_call.hpp"
#include "brougham/raster/edge_function.hpp"
#include "brougham/raster/fixed_point.hpp"
#include "brougham/raster/plane.hpp"
#include "brougham/raster/sample_pattern.hpp"
#include "brougham/raster/shader.hpp"

namespace brougham::raster {

struct Viewport {
    int width = 1, height = 1;
};

enum class SetupOutcome { visible, culled, degenerate, nonfinite, offscreen };

template <int N>
struct SetupTriangle {
    std::array<FixedPoint2, 3> vertices;              // snapped, clockwise on screen
    std::array<EdgeFunction, 3> edges;                // edges[i] is opposite vertices[i]
    int min_x = 0, min_y = 0, max_x = -1, max_y = -1; // inclusive pixel box, inside the viewport
    // Every plane's reference point is (min_x, min_y): one (x − rx, y − ry) serves them all.
    float reference_x() const { return float(min_x); }
    float reference_y() const { return float(min_y); }
    Plane depth;                   // window z in [0, 1]
    Plane inv_w;                   // 1/w
    std::array<Plane, N> varyings; // varying/w; the zero plane for one the shader does not read
    bool front_facing = true;

    // Whether the sample at sub-pixel position (px, py) is inside (fill rule applied).
    bool covers(std::int64_t px, std::int64_t py) const {
        return edges[0].inside(px, py) && edges[1].inside(px, py) && edges[2].inside(px, py);
    }
};

// Bit s set when sample s of pixel (x, y) is inside the triangle. Sample positions are
// integers in sub-pixel units, so this test is exact: the pixel centre is x·256 + 128. Both
// rasterizers test samples with this (the tiled one for its partial blocks at 4×).
template <int N>
std::uint32_t coverage_mask(const SetupTriangle<N>& tri, int x, int y, int samples) {
    std::uint32_t mask = 0;
    const auto pattern = sample_pattern(samples);
    for (int s = 0; s < samples; ++s) {
        const std::int64_t px = std::int64_t(x) * subpixel_scale + pattern[s].x;
        const std::int64_t py = std::int64_t(y) * subpixel_scale + pattern[s].y;
        if (tri.covers(px, py)) mask |= 1u << s;
    }
    return mask;
}

namespace detail {

// Fits f = c + a(x − rx) + b(y − ry) through three (x, y, f) points. Made once per triangle
// from its points, the reference point and `inv_area` = 1 / ((x1−x0)(y2−y0) − (x2−x0)(y1−y0)):
// one division serves all its planes (in double, so a and b are within an ulp of the quotient
// before they round to float).
struct PlaneFit {
    double dx1, dx2, dy1, dy2; // x1 − x0, x2 − x0, y1 − y0, y2 − y0
    double ox, oy;             // rx − x0, ry − y0
    double inv_area;

    static PlaneFit of(const std::array<double, 3>& x, const std::array<double, 3>& y,
                       double inv_area, float rx, float ry) {
        return {x[1] - x[0],       x[2] - x[0],       y[1] - y[0], y[2] - y[0],
                double(rx) - x[0], double(ry) - y[0], inv_area};
    }
    Plane operator()(double f0, double f1, double f2) const {
        const double a = ((f1 - f0) * dy2 - (f2 - f0) * dy1) * inv_area;
        const double b = ((f2 - f0) * dx1 - (f1 - f0) * dx2) * inv_area;
        const double c = f0 + a * ox + b * oy;
        return {float(a), float(b), float(c)};
    }
};

} // namespace detail

// Sets up one (already clipped) triangle. `mirrored` is det(world_from_object) < 0; `fit` are
// the varying components whose planes are fitted.
template <int N>
SetupOutcome setup_triangle(const ClipVertex<N>& c0, const ClipVertex<N>& c1,
                            const ClipVertex<N>& c2, Viewport viewport, FaceCull cull,
                            bool mirrored, VaryingMask fit, SetupTriangle<N>& out) {
    const std::array<const ClipVertex<N>*, 3> in{&c0, &c1, &c2};
    const float half_w = 0.5f * float(viewport.width), half_h = 0.5f * float(viewport.height);

    // 1–2. Perspective divide, viewport transform (y flips to point down), snap. Depth and 1/w
    // wait until the triangle survives the area and cull tests: most culled triangles never
    // need them.
    std::array<FixedPoint2, 3> snapped;
    for (int i = 0; i < 3; ++i) {
        const glm::vec4& p = in[i]->position;
        if (!(p.w > 0)) return SetupOutcome::degenerate; // only reachable through bad matrices
        const float x = p.x / p.w * half_w + half_w;
        const float y = half_h - p.y / p.w * half_h;
        if (!std::isfinite(x) || !std::isfinite(y)) return SetupOutcome::nonfinite;
        snapped[i] = {std::llrint(x * float(subpixel_scale)),
                      std::llrint(y * float(subpixel_scale))};
    }

    // 3. Twice the signed area, exact.
    std::int64_t area2 = (snapped[1].x - snapped[0].x) * (snapped[2].y - snapped[0].y) -
                         (snapped[2].x - snapped[0].x) * (snapped[1].y - snapped[0].y);
    if (area2 == 0) return SetupOutcome::degenerate;

    // 4. Counter-clockwise in y-up is clockwise in y-down's arithmetic: negative area.
    const bool front = (area2 < 0) != mirrored;
    if ((cull == FaceCull::back && !front) || (cull == FaceCull::front && front))
        return SetupOutcome::culled;
    out.front_facing = front;

    std::array<float, 3> z, inv_w;
    for (int i = 0; i < 3; ++i) {
        const glm::vec4& p = in[i]->position;
        z[i] = p.z / p.w * 0.5f + 0.5f;
        inv_w[i] = 1.0f / p.w;
        if (!std::isfinite(z[i]) || !std::isfinite(inv_w[i])) return SetupOutcome::nonfinite;
    }

    // 5. Clockwise on screen, so every edge function is positive inside.
    std::array<int, 3> order{0, 1, 2};
    if (area2 < 0) {
        std::swap(order[1], order[2]);
        area2 = -area2;
    }
    for (int i = 0; i < 3; ++i) out.vertices[i] = snapped[order[i]];
    for (int i = 0; i < 3; ++i)
        out.edges[i] = EdgeFunction::from(out.vertices[(i + 1) % 3], out.vertices[(i + 2) % 3]);

    // Pixel box: every pixel whose square meets the triangle's box, inside the viewport.
    std::int64_t lo_x = out.vertices[0].x, hi_x = lo_x, lo_y = out.vertices[0].y, hi_y = lo_y;
    for (const FixedPoint2& v : out.vertices) {
        lo_x = std::min(lo_x, v.x), hi_x = std::max(hi_x, v.x);
        lo_y = std::min(lo_y, v.y), hi_y = std::max(hi_y, v.y);
    }
    out.min_x = int(std::max<std::int64_t>(0, floor_div(lo_x, subpixel_scale)));
    out.min_y = int(std::max<std::int64_t>(0, floor_div(lo_y, subpixel_scale)));
    out.max_x = int(std::min<std::int64_t>(viewport.width - 1, floor_div(hi_x, subpixel_scale)));
    out.max_y = int(std::min<std::int64_t>(viewport.height - 1, floor_div(hi_y, subpixel_scale)));
    if (out.min_x > out.max_x || out.min_y > out.max_y) return SetupOutcome::offscreen;

    // 6. Planes, fitted to the snapped positions (in pixels).
    std::array<double, 3> px, py;
    for (int i = 0; i < 3; ++i) {
        px[i] = double(out.vertices[i].x) / double(subpixel_scale);
        py[i] = double(out.vertices[i].y) / double(subpixel_scale);
    }
    const double inv_area = double(subpixel_scale * subpixel_scale) / double(area2);
    const float rx = out.reference_x(), ry = out.reference_y();
    const detail::PlaneFit fit_plane = detail::PlaneFit::of(px, py, inv_area, rx, ry);
    const auto plane_of = [&](const std::array<float, 3>& f) {
        return fit_plane(f[order[0]], f[order[1]], f[order[2]]);
    };
    out.depth = plane_of(z);
    out.inv_w = plane_of(inv_w);
    // The varyings' planes, over all the components in one loop without branches (which the
    // compiler vectorizes); the planes of components the shader does not read are then
    // replaced by the zero plane, float by float (a select of the whole Plane keeps the
    // compiler from vectorizing the loop).
    const ClipVertex<N>& v0 = *in[order[0]];
    const ClipVertex<N>& v1 = *in[order[1]];
    const ClipVertex<N>& v2 = *in[order[2]];
    const float w0 = inv_w[order[0]], w1 = inv_w[order[1]], w2 = inv_w[order[2]];
    for (int k = 0; k < N; ++k) {
        const Plane plane =
            fit_plane(v0.varyings[k] * w0, v1.varyings[k] * w1, v2.varyings[k] * w2);
        const bool fitted = (fit >> k) & 1u;
        out.varyings[k] = {fitted ? plane.a : 0.0f, fitted ? plane.b : 0.0f,
                           fitted ? plane.c : 0.0f};
    }
    return SetupOutcome::visible;
}

} // namespace brougham::raster
