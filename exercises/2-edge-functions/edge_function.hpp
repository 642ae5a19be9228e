#pragma once
// Exercise 2: edge functions and the top-left fill rule (README.md). Write both functions in
// edge_function.cpp; checks.cpp holds them to brougham's own, and render.cpp draws the
// exercise's scene with them deciding which samples each triangle covers.
//
// Window space is brougham's: x right, y DOWN, in sub-pixel units (1/256 px: the pixel centre
// of pixel (i, j) is (256 i + 128, 256 j + 128)). A triangle is handed over with its vertices
// in clockwise order on screen, so its inside is on the right of each edge a → b as you walk
// it (y down). The rasterizer then decides, for each sample p and each edge a → b:
//     covered by this edge  ⇔  E(a, b, p) > 0, or E(a, b, p) = 0 and is_top_left(a, b)
// and a sample is in the triangle when all three edges cover it.

#include <cstdint>

#include "brougham/raster/fixed_point.hpp"

namespace student {

using brougham::raster::FixedPoint2; // { std::int64_t x, y; } in sub-pixel units

// The edge function of the directed edge a → b at p: twice the signed area of the triangle
// (a, b, p), positive when p is on the inside (the right, with y down) of a clockwise
// triangle's edge, zero on the line through a and b. Exact for every coordinate the
// rasterizer can produce (|x|, |y| < 2^29).
std::int64_t edge_function(FixedPoint2 a, FixedPoint2 b, FixedPoint2 p);

// Whether the edge a → b of a clockwise triangle is a top edge or a left edge, the edges that
// own the samples lying exactly on them.
bool is_top_left(FixedPoint2 a, FixedPoint2 b);

} // namespace student
