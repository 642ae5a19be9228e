#pragma once
// Coverage of an 8×8 block of pixels by one triangle, for the tiled rasterizer.
//
// The triangle's edge functions (raster/edge_function.hpp) rewritten as E(p) = c + a·px + b·py:
// the same integer, exact in int64 (|c| < 2^61 by the bound in raster/fixed_point.hpp), so
// stepping from one sample to the next is adding a constant — an integer add, no rounding —
// and every sample gets exactly the value the reference's per-sample formula gives. The
// top-left rule's bias is folded into c: inside ⇔ E + bias ≥ 0 ⇔ c' − dy·px + dx·py ≥ 0.

#include <array>
#include <cstdint>

#include "brougham/raster/fixed_point.hpp"
#include "brougham/raster/triangle_setup.hpp"

namespace brougham::raster {

inline constexpr int coverage_block = 8; // pixels per side of a coverage block

struct SteppedEdge {
    std::int64_t a = 0, b = 0; // ∂E/∂px = −dy, ∂E/∂py = dx (per sub-pixel unit)
    std::int64_t c = 0;        // E at sub-pixel (0, 0), bias included

    static SteppedEdge of(const EdgeFunction& e) {
        return {-e.dy, e.dx, e.dy * e.ax - e.dx * e.ay + e.bias};
    }
    // E + bias at sub-pixel position (px, py): ≥ 0 means inside.
    std::int64_t at(std::int64_t px, std::int64_t py) const { return c + a * px + b * py; }
    std::int64_t step_x() const { return a * subpixel_scale; } // one pixel right
    std::int64_t step_y() const { return b * subpixel_scale; } // one pixel down
};

enum class BlockCoverage { none, partial, full };

struct TriangleEdges {
    std::array<SteppedEdge, 3> edges;

    template <int N>
    static TriangleEdges of(const SetupTriangle<N>& tri) {
        return {{SteppedEdge::of(tri.edges[0]), SteppedEdge::of(tri.edges[1]),
                 SteppedEdge::of(tri.edges[2])}};
    }

    // Whether the 1× samples (pixel centres) of pixels [x0, x1] × [y0, y1] are all outside one
    // edge (none), all inside every edge (full), or neither. An edge function is linear, so its
    // extremes over the box of sample points are at the corners chosen by its gradient's signs.
    BlockCoverage classify(int x0, int y0, int x1, int y1) const {
        const std::int64_t sx0 = std::int64_t(x0) * subpixel_scale + half_pixel;
        const std::int64_t sy0 = std::int64_t(y0) * subpixel_scale + half_pixel;
        const std::int64_t wx = std::int64_t(x1 - x0), wy = std::int64_t(y1 - y0);
        bool full = true;
        for (const SteppedEdge& e : edges) {
            const std::int64_t at0 = e.at(sx0, sy0);
            const std::int64_t gx = e.step_x() * wx, gy = e.step_y() * wy;
            const std::int64_t hi = at0 + (gx > 0 ? gx : 0) + (gy > 0 ? gy : 0);
            const std::int64_t lo = at0 + (gx < 0 ? gx : 0) + (gy < 0 ? gy : 0);
            if (hi < 0) return BlockCoverage::none;
            if (lo < 0) full = false;
        }
        return full ? BlockCoverage::full : BlockCoverage::partial;
    }

    // Bit (y − y0)·8 + (x − x0) set when the centre of pixel (x, y) of the block at (x0, y0) is
    // inside, for the block's columns [first_column, first_column + width) and its first
    // `height` rows (the rest are 0; first_column + width ≤ 8, height ≤ 8). Each row is
    // evaluated as lanes of E_row + i·step_x: integer only, so any evaluation order gives the
    // same bits.
    std::uint64_t coverage_1x(int x0, int y0, int first_column, int width, int height) const {
        const std::int64_t sx0 = std::int64_t(x0 + first_column) * subpixel_scale + half_pixel;
        const std::int64_t sy0 = std::int64_t(y0) * subpixel_scale + half_pixel;
        std::int64_t row[3], step_x[3], step_y[3];
        for (int k = 0; k < 3; ++k) {
            row[k] = edges[k].at(sx0, sy0);
            step_x[k] = edges[k].step_x();
            step_y[k] = edges[k].step_y();
        }
        std::uint64_t mask = 0;
        for (int y = 0; y < height; ++y) {
            std::uint32_t bits = 0;
            // Only the block's own columns: most blocks of small triangles are 1–3 pixels wide.
            for (int i = 0; i < width; ++i) {
                const bool in = (row[0] + i * step_x[0] >= 0) & (row[1] + i * step_x[1] >= 0) &
                                (row[2] + i * step_x[2] >= 0);
                bits |= std::uint32_t(in) << i;
            }
            mask |= std::uint64_t(bits) << (8 * y + first_column);
            for (int k = 0; k < 3; ++k) row[k] += step_y[k];
        }
        return mask;
    }
};

} // namespace brougham::raster
