#pragma once
// Per-tile lists of triangle indices for one primitive-stage range, stored flat.
//
// A counting sort by tile: one pass counts the tiles each triangle's pixel box touches, a prefix
// sum gives each tile its slice, a second pass fills the slices in triangle order. Two passes
// over the boxes cost less than one small vector per tile per range (a 1M-triangle draw at
// 1080p has 245 ranges × 510 tiles), and each tile's ids stay in submission order. The first
// pass also estimates, per tile, how many of its pixels the triangles cover, with multiplicity:
// the tile pass's measure of how much overdraw a tile sees (raster/tiled_rasterizer.cpp), had
// here from the boxes the pass reads anyway.

#include <cstdint>
#include <vector>

#include "brougham/raster/detail/tile_grid.hpp"

namespace brougham::raster {

class TileBins {
public:
    // `boxes(i, f)` calls f(min_x, min_y, max_x, max_y, fill) with triangle i's inclusive pixel
    // box and the share of the box's pixels it covers, in [0, 1] (its area over the box's).
    template <class Boxes>
    void build(const TileGrid& grid, std::uint32_t triangle_count, Boxes&& boxes) {
        offsets_.assign(std::size_t(grid.tile_count()) + 1, 0);
        covered_.assign(std::size_t(grid.tile_count()), 0.0f);
        for (std::uint32_t t = 0; t < triangle_count; ++t)
            boxes(t, [&](int x0, int y0, int x1, int y1, float fill) {
                grid.for_each_tile_part(x0, y0, x1, y1, [&](int tile, int pixels) {
                    ++offsets_[std::size_t(tile) + 1];
                    covered_[std::size_t(tile)] += float(pixels) * fill;
                });
            });
        for (std::size_t i = 1; i < offsets_.size(); ++i) offsets_[i] += offsets_[i - 1];
        ids_.resize(offsets_.back());
        std::vector<std::uint32_t> cursor(offsets_.begin(), offsets_.end() - 1);
        for (std::uint32_t t = 0; t < triangle_count; ++t)
            boxes(t, [&](int x0, int y0, int x1, int y1, float) {
                grid.for_each_tile(x0, y0, x1, y1,
                                   [&](int tile) { ids_[cursor[std::size_t(tile)]++] = t; });
            });
    }

    // The triangle indices binned into `tile`, in submission order.
    const std::uint32_t* begin(int tile) const { return ids_.data() + offsets_[std::size_t(tile)]; }
    const std::uint32_t* end(int tile) const {
        return ids_.data() + offsets_[std::size_t(tile) + 1];
    }
    bool empty(int tile) const {
        return offsets_[std::size_t(tile)] == offsets_[std::size_t(tile) + 1];
    }
    // The estimate of the pixels of `tile` that the triangles binned into it cover, with
    // multiplicity: each box's pixels inside the tile times the share of its box the triangle
    // fills (a box is inside the frame, so inside a tile is inside its rect).
    float covered_pixels(int tile) const { return covered_[std::size_t(tile)]; }

    // Bytes the bins hold now.
    std::size_t bytes() const {
        return (offsets_.capacity() + ids_.capacity()) * sizeof(std::uint32_t) +
               covered_.capacity() * sizeof(float);
    }

private:
    std::vector<std::uint32_t> offsets_; // tile t's ids are ids_[offsets_[t], offsets_[t + 1])
    std::vector<std::uint32_t> ids_;
    std::vector<float> covered_; // per tile
};

} // namespace brougham::raster
