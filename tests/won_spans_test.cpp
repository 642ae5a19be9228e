// Deferred shading's index from triangle to the pixels it won (raster/detail/won_spans.hpp):
// every pixel whose winner is one of the run's ids lands in exactly one span of that id, in
// tile order, and a winner outside the run is in none.

#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "brougham/raster/detail/tile_grid.hpp"
#include "brougham/raster/detail/won_spans.hpp"
#include "brougham/raster/render_target.hpp"

namespace brougham::raster::detail {
namespace {

// A tile's storage (64 pixels a row) at (64, 128) of a frame, cut by the frame's right edge.
struct Tile {
    TileRect rect{64, 128, 64 + 43, 128 + 63};
    RenderTarget target{nullptr, nullptr, nullptr, nullptr, 108, 1080, 1, 64, 128, tile_size};
    std::vector<std::uint32_t> winners = std::vector<std::uint32_t>(tile_size * tile_size, 0);

    std::uint32_t& at(int x, int y) { return winners[target.pixel(x, y)]; }
};

TEST(WonSpans, EveryPixelOfTheRunIsInOneSpanOfItsWinnerInTileOrder) {
    Tile tile;
    std::mt19937 rng(3);
    const std::uint32_t first_id = 100, count = 7;
    // Winners from the run, from before it (an earlier run, another tile) and 0 (none).
    for (std::uint32_t& w : tile.winners) {
        const std::uint32_t pick = rng() % 10;
        w = pick < 7 ? first_id + pick : pick == 7 ? first_id - 1 : pick == 8 ? 3 : 0;
    }
    // Past the frame's edge (x > rect.x1) the last span still reads the storage, and the index
    // takes what it holds (the first pass never writes there): the check below counts it too.
    WonSpans index;
    index.sort(tile.winners.data(), tile.target, tile.rect, first_id, count);

    std::vector<int> seen(tile.winners.size(), 0);
    for (std::uint32_t id = first_id; id < first_id + count; ++id) {
        int last_y = -1, last_x = -1;
        for (const WonSpan& span : index.of(id)) {
            ASSERT_NE(span.lanes, 0u);
            ASSERT_EQ((span.x0 - tile.rect.x0) % 8, 0);
            ASSERT_TRUE(span.y > last_y || (span.y == last_y && span.x0 > last_x))
                << "spans of one id in tile order";
            last_y = span.y, last_x = span.x0;
            for (int i = 0; i < 8; ++i) {
                if (!(span.lanes & (1u << i))) continue;
                ASSERT_EQ(tile.at(span.x0 + i, span.y), id);
                ++seen[tile.target.pixel(span.x0 + i, span.y)];
            }
        }
    }
    for (int y = tile.rect.y0; y <= tile.rect.y1; ++y)
        for (int x = tile.rect.x0; x < tile.rect.x0 + 48; ++x) { // the spans of x0..x1
            const std::uint32_t w = tile.at(x, y);
            const bool in_run = w >= first_id && w < first_id + count;
            EXPECT_EQ(seen[tile.target.pixel(x, y)], in_run ? 1 : 0)
                << "pixel (" << x << ", " << y << ") won by " << w;
        }
}

TEST(WonSpans, AnIdThatWonNothingHasNoSpans) {
    Tile tile;
    for (int x = tile.rect.x0; x < tile.rect.x0 + 8; ++x) tile.at(x, tile.rect.y0) = 10;
    WonSpans index;
    index.sort(tile.winners.data(), tile.target, tile.rect, 9, 3);
    EXPECT_TRUE(index.of(9).empty());
    ASSERT_EQ(index.of(10).size(), 1u);
    EXPECT_EQ(index.of(10)[0].lanes, 0xFFu);
    EXPECT_EQ(index.of(10)[0].y, tile.rect.y0);
    EXPECT_TRUE(index.of(11).empty());
}

} // namespace
} // namespace brougham::raster::detail
