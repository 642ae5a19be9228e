#pragma once
// Exercise 3: perspective-correct interpolation (README.md). Write it in
// perspective_correct.cpp; checks.cpp holds it to brougham's own, and render.cpp draws the
// exercise's scene with it giving every varying (here the checker's texture coordinates) at
// every pixel.

#include <array>

namespace student {

// The value of a varying at a point of a triangle, perspective-correct.
//   screen_weights  (λ0, λ1, λ2): the point's barycentric weights in screen space — linear in
//                   window x and y, each ≥ 0 inside the triangle, summing to 1;
//   clip_w          each vertex's clip-space w (> 0: its distance along the view direction
//                   for a perspective camera);
//   values          each vertex's value of the varying.
float perspective_correct(const std::array<float, 3>& screen_weights,
                          const std::array<float, 3>& clip_w, const std::array<float, 3>& values);

} // namespace student
