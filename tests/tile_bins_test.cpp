// The per-tile bins of one range (raster/detail/tile_bins.hpp): each tile lists the triangles
// whose boxes touch it in submission order, and sums the pixels of those boxes inside it, each
// weighted by the share of its box the triangle fills.

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "brougham/raster/detail/tile_bins.hpp"
#include "brougham/raster/detail/tile_grid.hpp"

namespace brougham::raster {
namespace {

TEST(TileBins, EachTileListsItsBoxesInOrderAndSumsTheirFilledPixelsInsideIt) {
    const int width = 300, height = 200; // edge tiles cut by the frame
    const TileGrid grid(width, height);
    std::mt19937 rng(9);
    std::vector<std::array<int, 4>> boxes;
    std::vector<float> fills;
    for (int i = 0; i < 500; ++i) {
        const int x0 = int(rng() % width), y0 = int(rng() % height);
        const int x1 = std::min(width - 1, x0 + int(rng() % (i % 5 == 0 ? 200 : 20)));
        const int y1 = std::min(height - 1, y0 + int(rng() % (i % 7 == 0 ? 150 : 20)));
        boxes.push_back({x0, y0, x1, y1});
        fills.push_back(float(rng() % 1000) / 1000.0f);
    }
    TileBins bins;
    bins.build(grid, std::uint32_t(boxes.size()), [&](std::uint32_t t, auto&& box) {
        box(boxes[t][0], boxes[t][1], boxes[t][2], boxes[t][3], fills[t]);
    });

    for (int tile = 0; tile < grid.tile_count(); ++tile) {
        const TileRect rect = grid.rect(tile);
        std::vector<std::uint32_t> expected;
        float covered = 0; // in the bins' order: the same float sum
        for (std::uint32_t t = 0; t < boxes.size(); ++t) {
            const int w = std::min(boxes[t][2], rect.x1) - std::max(boxes[t][0], rect.x0) + 1;
            const int h = std::min(boxes[t][3], rect.y1) - std::max(boxes[t][1], rect.y0) + 1;
            if (w <= 0 || h <= 0) continue;
            expected.push_back(t);
            covered += float(w * h) * fills[t];
        }
        EXPECT_EQ(std::vector<std::uint32_t>(bins.begin(tile), bins.end(tile)), expected)
            << "tile " << tile;
        EXPECT_EQ(bins.empty(tile), expected.empty()) << "tile " << tile;
        EXPECT_EQ(bins.covered_pixels(tile), covered) << "tile " << tile;
    }
}

} // namespace
} // namespace brougham::raster
