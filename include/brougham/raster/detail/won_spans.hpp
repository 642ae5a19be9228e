#pragma once
// Deferred shading's index from triangle to pixels (raster/detail/tile_raster.hpp). After the
// first pass of a run of draws, each pixel of the tile holds the id of the last triangle to pass
// its depth test; the second pass shades each triangle at the pixels it won. Rather than scan
// every triangle's box for its id (a run that covers the tile n times over would read the
// tile's winners about 2n times), one scan of the tile sorts its 8-pixel spans by winner, so
// each triangle reads only its own spans. Ids count up from the run's first, in the order the
// second pass takes the triangles; a winner outside the run's ids (left by an earlier run or
// another tile: ids only grow) is no span of the run.

#include <cstdint>
#include <span>
#include <vector>

#include "brougham/raster/detail/tile_grid.hpp"
#include "brougham/raster/render_target.hpp"

namespace brougham::raster::detail {

// Pixels (x0 + i, y) for each bit i of `lanes`, i in [0, 8), x0 on the tile's 8-pixel grid.
struct WonSpan {
    std::int32_t x0, y;
    std::uint32_t lanes;
};

class WonSpans {
public:
    // Sorts the spans of `rect` by the winner of their pixels among the ids
    // [first_id, first_id + count): `winners` is laid out as `target`'s pixels, a tile's storage
    // whose rows hold the tile's whole width (every span on the grid lies in it).
    void sort(const std::uint32_t* winners, const RenderTarget& target, const TileRect& rect,
              std::uint32_t first_id, std::uint32_t count);

    // The spans won by `id`, one of the sorted ids, in tile order.
    std::span<const WonSpan> of(std::uint32_t id) const {
        const std::size_t k = id - first_id_;
        return {spans_.data() + first_[k], spans_.data() + first_[k + 1]};
    }

private:
    std::uint32_t first_id_ = 0;
    std::vector<std::uint32_t> first_;   // per id − first_id: its first span; one more at the end
    std::vector<WonSpan> found_, spans_; // in tile order; then sorted by id
    std::vector<std::uint32_t> found_id_;
};

} // namespace brougham::raster::detail
