#pragma once
// A quantity that is linear in screen space: f(x, y) = c + a·(x − rx) + b·(y − ry).
//
// Depth (z/w), 1/w and each varying/w are such planes. (rx, ry) is the integer corner of the
// triangle's pixel bounding box, shared by all its planes and kept once, in the set-up triangle
// (SetupTriangle::reference_x/y), so x − rx is small and exact and c stays well conditioned even
// for triangles far from the origin. Every rasterizer evaluates a plane at the sample itself,
// with exactly this expression and operation order — never by incremental stepping and never
// with FMA (-ffp-contract=off) — so two rasterizers, or two SIMD lanes, get the same bits.

#include "brougham/raster/float_lanes.hpp"

namespace brougham::raster {

struct Plane {
    float a = 0, b = 0, c = 0; // df/dx, df/dy (per pixel), f at the reference point

    // f at (x, y), given dx = x − rx and dy = y − ry. The planes of one set-up triangle share
    // their reference point, so the pixel stage forms the offsets once per sample for all.
    float at_offset(float dx, float dy) const { return (a * dx + b * dy) + c; }
    // The same at W points of one row: lane i is at_offset(dx[i], dy), bit for bit.
    template <int W>
    FloatLanes<W> at_offset(const FloatLanes<W>& dx, float dy) const {
        return (a * dx + b * dy) + c;
    }
};

} // namespace brougham::raster
