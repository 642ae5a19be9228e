#pragma once
// The framebuffer cut into 64×64-pixel tiles, row-major; edge tiles are smaller when the size
// is not a multiple of 64.

#include <algorithm>

namespace brougham::raster {

inline constexpr int tile_size = 64;

struct TileRect {
    int x0, y0, x1, y1; // inclusive pixel bounds
};

class TileGrid {
public:
    TileGrid(int width, int height)
        : width_(width)
        , height_(height)
        , columns_((width + tile_size - 1) / tile_size)
        , rows_((height + tile_size - 1) / tile_size) {}

    int columns() const { return columns_; }
    int rows() const { return rows_; }
    int tile_count() const { return columns_ * rows_; }

    TileRect rect(int tile) const {
        const int tx = tile % columns_, ty = tile / columns_;
        return {tx * tile_size, ty * tile_size, std::min(width_, (tx + 1) * tile_size) - 1,
                std::min(height_, (ty + 1) * tile_size) - 1};
    }

    // Calls f(tile) for every tile the inclusive pixel box touches, row-major.
    template <class F>
    void for_each_tile(int x0, int y0, int x1, int y1, F&& f) const {
        for (int ty = y0 / tile_size; ty <= y1 / tile_size; ++ty)
            for (int tx = x0 / tile_size; tx <= x1 / tile_size; ++tx) f(ty * columns_ + tx);
    }
    // The same, calling f(tile, pixels) with the number of the box's pixels inside the tile
    // (the box lies inside the frame).
    template <class F>
    void for_each_tile_part(int x0, int y0, int x1, int y1, F&& f) const {
        for (int ty = y0 / tile_size; ty <= y1 / tile_size; ++ty) {
            const int rows =
                std::min(y1, ty * tile_size + tile_size - 1) - std::max(y0, ty * tile_size) + 1;
            for (int tx = x0 / tile_size; tx <= x1 / tile_size; ++tx) {
                const int columns =
                    std::min(x1, tx * tile_size + tile_size - 1) - std::max(x0, tx * tile_size) + 1;
                f(ty * columns_ + tx, rows * columns);
            }
        }
    }

private:
    int width_, height_, columns_, rows_;
};

} // namespace brougham::raster
