#pragma once
// Primitive stage: assemble triangles, drop non-finite ones, clip, set up and cull, in
// submission order. Both rasterizers run exactly this code, so they see the same triangles.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "brougham/raster/clipping.hpp"
#include "brougham/raster/draw_call.hpp"
#include "brougham/raster/draw_stats.hpp"
#include "brougham/raster/triangle_setup.hpp"

namespace brougham::raster {

inline bool is_finite(const glm::vec4& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w);
}

// Triangles [first, last) of the index buffer, their clip vertices from vertex(i) for index i
// (a ClipVertex<N> or a reference to one); calls emit(const SetupTriangle<N>&) for every
// triangle that survives, in order (a clipped triangle may yield several). `fit`: the varying
// components the shader reads (varyings_read_by), the only ones set-up fits planes for.
template <int N, class VertexOf, class Emit>
void run_primitive_stage_of(VertexOf&& vertex, const std::uint32_t* indices, std::size_t first,
                            std::size_t last, Viewport viewport, const DrawSettings& settings,
                            VaryingMask fit, DrawStats& stats, Emit&& emit) {
    const GuardBand band = GuardBand::for_viewport(viewport.width, viewport.height);
    SetupTriangle<N> setup;
    for (std::size_t t = first; t < last; ++t) {
        ++stats.triangles_in;
        const ClipVertex<N>& a = vertex(indices[3 * t + 0]);
        const ClipVertex<N>& b = vertex(indices[3 * t + 1]);
        const ClipVertex<N>& c = vertex(indices[3 * t + 2]);
        if (!is_finite(a.position) || !is_finite(b.position) || !is_finite(c.position)) {
            ++stats.nonfinite;
            continue;
        }
        const auto set_up = [&](const ClipVertex<N>& v0, const ClipVertex<N>& v1,
                                const ClipVertex<N>& v2) {
            switch (setup_triangle(v0, v1, v2, viewport, settings.cull, settings.mirrored, fit,
                                   setup)) {
            case SetupOutcome::visible:
                emit(setup);
                break;
            case SetupOutcome::culled:
                ++stats.culled;
                break;
            case SetupOutcome::degenerate:
                ++stats.degenerate;
                break;
            case SetupOutcome::nonfinite:
                ++stats.nonfinite;
                break;
            case SetupOutcome::offscreen:
                ++stats.rejected;
                break;
            }
        };
        // Nearly every triangle is inside every clip plane: set it up from the vertices
        // themselves, which is what clip_triangle would return (the same three vertices, one
        // fan triangle), without building the 9-vertex polygon.
        if ((outcode(a.position, band) | outcode(b.position, band) | outcode(c.position, band)) ==
            0) {
            set_up(a, b, c);
            continue;
        }
        const ClippedPolygon<N> polygon = clip_triangle(a, b, c, band);
        if (polygon.count == 0) {
            ++stats.rejected;
            continue;
        }
        if (polygon.clipped) ++stats.clipped;
        // The clipped polygon is convex: fan it from its first vertex.
        for (int i = 1; i + 1 < polygon.count; ++i)
            set_up(polygon.vertices[0], polygon.vertices[i], polygon.vertices[i + 1]);
    }
}

// The same over the vertex stage's output: vertices[i] for index i.
template <int N, class Emit>
void run_primitive_stage(const ClipVertex<N>* vertices, const std::uint32_t* indices,
                         std::size_t first, std::size_t last, Viewport viewport,
                         const DrawSettings& settings, VaryingMask fit, DrawStats& stats,
                         Emit&& emit) {
    run_primitive_stage_of<N>(
        [vertices](std::uint32_t i) -> const ClipVertex<N>& { return vertices[i]; }, indices, first,
        last, viewport, settings, fit, stats, emit);
}

} // namespace brougham::raster
