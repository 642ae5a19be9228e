#pragma once
// The tiles view: the set-up triangles binned into 64×64 tiles exactly as the tiled
// rasterizer bins them (each triangle's inclusive pixel box), drawn as a heatmap: a tile's
// pixels are tiles_heat_color(count / max count), labelled with the count.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/views/view_image.hpp"

namespace brougham {

// Set-up triangles per 64×64 tile (raster/detail/tile_grid.hpp, row-major), counted from each
// triangle's inclusive pixel box as raster/detail/tile_bins.hpp bins them.
std::vector<std::uint32_t> tile_triangle_counts(const Scene& scene, const SceneAssets& assets,
                                                int width, int height);
glm::vec3 tiles_heat_color(float t); // t in [0, 1]: black → blue → red → yellow → white
ViewImage tiles_view(const std::vector<std::uint32_t>& counts, int width, int height);

} // namespace brougham
