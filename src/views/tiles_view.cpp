// The tiles view: how many set-up triangles each 64×64 tile receives from binning.

#include "brougham/views/tiles_view.hpp"

#include <algorithm>
#include <string>

#include <glm/common.hpp>

#include "brougham/raster/detail/tile_grid.hpp"
#include "views/digit_font.hpp"
#include "views/scene_triangles.hpp"

namespace brougham {

std::vector<std::uint32_t> tile_triangle_counts(const Scene& scene, const SceneAssets& assets,
                                                int width, int height) {
    const raster::TileGrid grid(width, height);
    std::vector<std::uint32_t> counts(std::size_t(grid.tile_count()), 0);
    // The same box → tiles walk as TileBins::build.
    views::for_each_setup_triangle(
        scene, assets, width, height, [&](const raster::SetupTriangle<0>& tri) {
            grid.for_each_tile(tri.min_x, tri.min_y, tri.max_x, tri.max_y,
                               [&](int tile) { ++counts[std::size_t(tile)]; });
        });
    return counts;
}

glm::vec3 tiles_heat_color(float t) {
    static constexpr glm::vec3 stops[] = {{0.0f, 0.0f, 0.0f},
                                          {0.1f, 0.1f, 0.8f},
                                          {0.9f, 0.1f, 0.1f},
                                          {1.0f, 0.9f, 0.0f},
                                          {1.0f, 1.0f, 1.0f}};
    const float x = std::clamp(t, 0.0f, 1.0f) * 4.0f;
    const int i = std::min(int(x), 3);
    return glm::mix(stops[i], stops[i + 1], x - float(i));
}

ViewImage tiles_view(const std::vector<std::uint32_t>& counts, int width, int height) {
    const raster::TileGrid grid(width, height);
    const std::uint32_t most = std::max<std::uint32_t>(
        1, counts.empty() ? 1 : *std::max_element(counts.begin(), counts.end()));
    ViewImage out{width, height, std::vector<glm::vec3>(std::size_t(width) * std::size_t(height))};
    for (int tile = 0; tile < grid.tile_count(); ++tile) {
        const raster::TileRect r = grid.rect(tile);
        const std::uint32_t count = counts[std::size_t(tile)];
        const glm::vec3 fill = tiles_heat_color(float(count) / float(most));
        for (int y = r.y0; y <= r.y1; ++y)
            for (int x = r.x0; x <= r.x1; ++x) {
                // A one-pixel grey border on each tile's top and left shows the grid.
                const bool border = x == r.x0 || y == r.y0;
                out.pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)] =
                    border ? glm::vec3(0.25f) : fill;
            }
        // The count in the tile's top-left corner, in a colour that reads on the fill.
        const float luma = 0.3f * fill.r + 0.6f * fill.g + 0.1f * fill.b;
        const std::string label = std::to_string(count);
        if (views::text_width(label, 2) + 6 <= r.x1 - r.x0 && r.y1 - r.y0 >= 16)
            views::draw_text(label, r.x0 + 4, r.y0 + 4, 2,
                             luma > 0.5f ? glm::vec3(0.0f) : glm::vec3(1.0f), out.pixels, width,
                             height);
    }
    return out;
}

} // namespace brougham
