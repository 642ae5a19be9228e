#pragma once
// Integer edge functions and the top-left fill rule.
//
// For the directed edge a → b, E(p) = (b.x − a.x)(p.y − a.y) − (b.y − a.y)(p.x − a.x), in
// sub-pixel units, exact in int64 (see raster/fixed_point.hpp for the bound). Setup orders each
// triangle so that its interior has E > 0 for all three edges (clockwise on screen, y down).
//
// A sample exactly on an edge (E = 0) belongs to the triangle for which that edge is a top or
// left edge (Direct3D 10's rule, in y-down window space): with the clockwise order,
//   top edge:  horizontal (dy = 0) and running right (dx > 0) — it is above the interior;
//   left edge: running up (dy < 0) — the interior is on its right.
// Two triangles sharing an edge see it with opposite directions, so exactly one of them owns
// the samples on it: no gaps, no double hits.

#include <cstdint>

#include "brougham/raster/fixed_point.hpp"

namespace brougham::raster {

struct EdgeFunction {
    std::int64_t dx = 0, dy = 0; // b − a
    std::int64_t ax = 0, ay = 0; // a
    std::int64_t bias = 0;       // 0 on top-left edges, −1 elsewhere: E + bias ≥ 0 means inside

    static EdgeFunction from(FixedPoint2 a, FixedPoint2 b) {
        EdgeFunction e;
        e.dx = b.x - a.x;
        e.dy = b.y - a.y;
        e.ax = a.x;
        e.ay = a.y;
        const bool top = e.dy == 0 && e.dx > 0;
        const bool left = e.dy < 0;
        e.bias = (top || left) ? 0 : -1;
        return e;
    }

    // E(p), exact.
    std::int64_t at(std::int64_t px, std::int64_t py) const {
        return dx * (py - ay) - dy * (px - ax);
    }

    // Whether sample p is on the inside of this edge, fill rule applied.
    bool inside(std::int64_t px, std::int64_t py) const { return at(px, py) + bias >= 0; }
};

} // namespace brougham::raster
