#pragma once
// The wireframe view: the shaded picture with every set-up triangle's snapped edges drawn over
// it in wire_color, one pixel wide, no depth test (hidden edges of front faces show; culled
// faces do not).

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "brougham/image/image.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"

namespace brougham {

// A projected triangle edge in window coordinates (x right, y down, pixel centres at +0.5),
// from the snapped vertices of a set-up triangle.
struct ScreenEdge {
    glm::vec2 a, b;
};

// Every edge of every triangle the rasterizers would draw for `scene` at width × height
// (clipped, culled and snapped as they do), three per triangle, in submission order.
std::vector<ScreenEdge> scene_edges(const Scene& scene, const SceneAssets& assets, int width,
                                    int height);

inline constexpr glm::vec3 wire_color{1.0f, 0.45f, 0.0f}; // linear orange

// Draws each edge one pixel wide over image.color: for n = ⌈max(|Δx|, |Δy|)⌉ steps, the pixel
// containing a + (b − a)·i/n, i = 0…n, so every drawn pixel's centre lies within √2/2 px of the
// edge. Edges are clipped to the image first.
void draw_wireframe(const std::vector<ScreenEdge>& edges, glm::vec3 color, Image& image);

} // namespace brougham
