#pragma once
// Per-tile lists of triangle indices for one primitive-stage range, stored flat.
//
// A counting sort by tile: one pass counts the tiles each triangle's pixel box touches, a prefix
// sum gives each tile its slice, a second pass fills the slices in triangle order. Two passes
// over the boxes cost less than one small vector per tile per range (a 1M-triangle draw at
// 1080p has 245 ranges × 510 tiles), and each tile's ids stay in submission order. The first
// pass also sums, per tile, the pixels of the boxes inside it: the tile pass's measure of how
// much overdraw a tile may see (raster/tiled_rasterizer.cpp), had here from the boxes the pass
// reads anyway.

#include <cstdint>
#include <vector>

#include "brougham/raster/detail/tile_grid.hpp"

namespace brougham::raster {

class TileBins {
public:
    // `boxes(i, f)` calls f(min_x, min_y, max_x, max_y) with triangle i's inclusive pixel box.
    template <class Boxes>
    void build(const TileGrid& grid, std::uint32_t triangle_count, Boxes&& boxes) {
        offsets_.assign(std::size_t(grid.tile_count()) + 1, 0);
        box_pixels_.assign(std::size_t(grid.tile_count()), 0);
        for (std::uint32_t t = 0; t < triangle_count; ++t)
            boxes(t, [&](int x0, int y0, int x1, int y1) {
                grid.for_each_tile_part(x0, y0, x1, y1, [&](int tile, int pixels) {
                    ++offsets_[std::size_t(tile) + 1];
                    box_pixels_[std::size_t(tile)] += std::uint32_t(pixels);
                });
            });
        for (std::size_t i = 1; i < offsets_.size(); ++i) offsets_[i] += offsets_[i - 1];
        ids_.resize(offsets_.back());
        std::vector<std::uint32_t> cursor(offsets_.begin(), offsets_.end() - 1);
        for (std::uint32_t t = 0; t < triangle_count; ++t)
            boxes(t, [&](int x0, int y0, int x1, int y1) {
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
    // The pixels of `tile` that the boxes of the triangles binned into it cover, with
    // multiplicity (each box is inside the frame, so inside a tile is inside its rect).
    std::uint32_t box_pixels(int tile) const { return box_pixels_[std::size_t(tile)]; }

    // Bytes the bins hold now.
    std::size_t bytes() const {
        return (offsets_.capacity() + ids_.capacity() + box_pixels_.capacity()) *
               sizeof(std::uint32_t);
    }

private:
    std::vector<std::uint32_t> offsets_; // tile t's ids are ids_[offsets_[t], offsets_[t + 1])
    std::vector<std::uint32_t> ids_;
    std::vector<std::uint32_t> box_pixels_; // per tile (a range of a few thousand triangles,
                                            // each at most 4096 pixels of a tile: 32 bits hold it)
};

} // namespace brougham::raster
