#pragma once
// Homogeneous clipping, before the perspective divide.
//
// A triangle is clipped against near (z ≥ −w) and far (z ≤ w) and against a guard band in x
// and y (|x|, |y| ≤ g·w, with g·w wide enough that only absurd triangles ever touch it: see
// raster/fixed_point.hpp). Sutherland–Hodgman, planes always in the same order. The rules that
// keep meshes crack-free:
//   - a vertex inside every plane is passed through bit for bit;
//   - an edge is always interpolated from the same endpoint whichever triangle (AB or BA)
//     it belongs to: the endpoints are put in a canonical order (lexicographic on the clip
//     position) before computing the intersection, so neighbours get the same new vertex.
// The polygon that survives is a convex fan of at most 3 + 6 vertices. A triangle crossing the
// near plane is clipped, never dropped or wrapped around through infinity.

#include <array>
#include <cstdint>
#include <tuple>

#include "brougham/raster/clip_vertex.hpp"
#include "brougham/raster/fixed_point.hpp"

namespace brougham::raster {

enum ClipPlane : int {
    clip_near,
    clip_far,
    clip_left,
    clip_right,
    clip_bottom,
    clip_top,
    clip_plane_count
};

inline constexpr int max_clipped_vertices = 3 + clip_plane_count;

// The guard band in normalized device units for a viewport of the given size.
struct GuardBand {
    float x = 1, y = 1;
    static GuardBand for_viewport(int width, int height) {
        return {guard_band_pixels / (0.5f * float(width)),
                guard_band_pixels / (0.5f * float(height))};
    }
};

// Signed distance of p to a clip plane: inside when ≥ 0.
inline float clip_distance(ClipPlane plane, const glm::vec4& p, GuardBand band) {
    switch (plane) {
    case clip_near:
        return p.z + p.w;
    case clip_far:
        return p.w - p.z;
    case clip_left:
        return p.x + band.x * p.w;
    case clip_right:
        return band.x * p.w - p.x;
    case clip_bottom:
        return p.y + band.y * p.w;
    case clip_top:
        return band.y * p.w - p.y;
    default:
        return 0;
    }
}

// Bit p set when the position is outside plane p.
inline std::uint32_t outcode(const glm::vec4& p, GuardBand band) {
    std::uint32_t code = 0;
    for (int plane = 0; plane < clip_plane_count; ++plane)
        if (clip_distance(ClipPlane(plane), p, band) < 0) code |= 1u << plane;
    return code;
}

template <int N>
struct ClippedPolygon {
    std::array<ClipVertex<N>, max_clipped_vertices> vertices;
    int count = 0;        // 0 (rejected) or ≥ 3
    bool clipped = false; // some plane actually cut the triangle
};

namespace detail {

inline bool canonical_less(const glm::vec4& a, const glm::vec4& b) {
    return std::tie(a.x, a.y, a.z, a.w) < std::tie(b.x, b.y, b.z, b.w);
}

// The point where edge ab crosses `plane`, computed from the canonical endpoint so that ab and
// ba give the same bits.
template <int N>
ClipVertex<N> intersect(const ClipVertex<N>& a, const ClipVertex<N>& b, ClipPlane plane,
                        GuardBand band) {
    const bool swap = canonical_less(b.position, a.position);
    const ClipVertex<N>& p = swap ? b : a;
    const ClipVertex<N>& q = swap ? a : b;
    const float dp = clip_distance(plane, p.position, band);
    const float dq = clip_distance(plane, q.position, band);
    const float t = dp / (dp - dq);
    ClipVertex<N> r;
    for (int c = 0; c < 4; ++c) r.position[c] = p.position[c] + t * (q.position[c] - p.position[c]);
    for (int i = 0; i < N; ++i) r.varyings[i] = p.varyings[i] + t * (q.varyings[i] - p.varyings[i]);
    return r;
}

} // namespace detail

// Clips one triangle. The output keeps the input's winding.
template <int N>
ClippedPolygon<N> clip_triangle(const ClipVertex<N>& v0, const ClipVertex<N>& v1,
                                const ClipVertex<N>& v2, GuardBand band) {
    ClippedPolygon<N> out;
    const std::uint32_t c0 = outcode(v0.position, band), c1 = outcode(v1.position, band),
                        c2 = outcode(v2.position, band);
    if (c0 & c1 & c2) return out; // wholly outside one plane
    out.vertices[0] = v0;
    out.vertices[1] = v1;
    out.vertices[2] = v2;
    out.count = 3;
    const std::uint32_t crossed = c0 | c1 | c2;
    if (crossed == 0) return out; // wholly inside: vertices pass through untouched
    out.clipped = true;

    std::array<ClipVertex<N>, max_clipped_vertices> scratch;
    for (int plane = 0; plane < clip_plane_count; ++plane) {
        if (!(crossed & (1u << plane))) continue;
        int kept = 0;
        for (int i = 0; i < out.count; ++i) {
            const ClipVertex<N>& cur = out.vertices[i];
            const ClipVertex<N>& next = out.vertices[(i + 1) % out.count];
            const bool cur_in = clip_distance(ClipPlane(plane), cur.position, band) >= 0;
            const bool next_in = clip_distance(ClipPlane(plane), next.position, band) >= 0;
            if (cur_in) scratch[kept++] = cur;
            if (cur_in != next_in)
                scratch[kept++] = detail::intersect(cur, next, ClipPlane(plane), band);
        }
        out.count = kept;
        for (int i = 0; i < kept; ++i) out.vertices[i] = scratch[i];
        if (kept < 3) {
            out.count = 0;
            return out;
        }
    }
    return out;
}

} // namespace brougham::raster
