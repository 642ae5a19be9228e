// The wireframe view: the set-up triangles' snapped edges, drawn over the shaded image.

#include "brougham/views/wireframe_view.hpp"

#include <algorithm>
#include <cmath>

#include "views/scene_triangles.hpp"

namespace brougham {

std::vector<ScreenEdge> scene_edges(const Scene& scene, const SceneAssets& assets, int width,
                                    int height) {
    std::vector<ScreenEdge> edges;
    views::for_each_setup_triangle(
        scene, assets, width, height, [&](const raster::SetupTriangle<0>& tri) {
            // Snapped sub-pixel units back to pixels.
            glm::vec2 p[3];
            for (int i = 0; i < 3; ++i)
                p[i] = glm::vec2(float(tri.vertices[i].x), float(tri.vertices[i].y)) /
                       float(raster::subpixel_scale);
            edges.push_back({p[0], p[1]});
            edges.push_back({p[1], p[2]});
            edges.push_back({p[2], p[0]});
        });
    return edges;
}

namespace {

// Liang–Barsky: clips the segment to [0, width] × [0, height]; false when nothing is left.
bool clip_segment(glm::vec2& a, glm::vec2& b, float width, float height) {
    const glm::vec2 d = b - a;
    float t0 = 0, t1 = 1;
    const float p[4] = {-d.x, d.x, -d.y, d.y};
    const float q[4] = {a.x, width - a.x, a.y, height - a.y};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0) {
            if (q[i] < 0) return false;
            continue;
        }
        const float t = q[i] / p[i];
        if (p[i] < 0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    const glm::vec2 start = a + d * t0, end = a + d * t1;
    a = start, b = end;
    return true;
}

} // namespace

void draw_wireframe(const std::vector<ScreenEdge>& edges, glm::vec3 color, Image& image) {
    for (ScreenEdge e : edges) {
        if (!clip_segment(e.a, e.b, float(image.width), float(image.height))) continue;
        const glm::vec2 d = e.b - e.a;
        const int steps = std::max(1, int(std::ceil(std::max(std::fabs(d.x), std::fabs(d.y)))));
        for (int i = 0; i <= steps; ++i) {
            const glm::vec2 p = e.a + d * (float(i) / float(steps));
            // The pixel containing p (a point on the far image border belongs to the last one).
            const int x = std::clamp(int(std::floor(p.x)), 0, image.width - 1);
            const int y = std::clamp(int(std::floor(p.y)), 0, image.height - 1);
            image.color[std::size_t(y) * std::size_t(image.width) + std::size_t(x)] = color;
        }
    }
}

} // namespace brougham
