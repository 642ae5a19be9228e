#include "brougham/raster/detail/won_spans.hpp"

#include <bit>

#include "brougham/raster/detail/block_coverage.hpp"

namespace brougham::raster::detail {

namespace {

constexpr int span = coverage_block; // 8 pixels: a coverage block's row

// The lanes of an 8-pixel span whose winner is `id`.
std::uint32_t lanes_won_by(const std::uint32_t* winners, std::uint32_t id) {
    std::uint32_t lanes = 0;
    for (int i = 0; i < span; ++i) lanes |= std::uint32_t(winners[i] == id) << i;
    return lanes;
}

} // namespace

void WonSpans::sort(const std::uint32_t* winners, const RenderTarget& target, const TileRect& rect,
                    std::uint32_t first_id, std::uint32_t count) {
    first_id_ = first_id;
    found_.clear();
    found_id_.clear();
    first_.assign(std::size_t(count) + 1, 0);
    // Each span's winners: one pass over its lanes per distinct winner, so a span with one
    // winner (the common case) takes one.
    for (int y = rect.y0; y <= rect.y1; ++y)
        for (int x0 = rect.x0; x0 <= rect.x1; x0 += span) {
            const std::uint32_t* w = winners + target.pixel(x0, y);
            for (std::uint32_t left = (1u << span) - 1; left != 0;) {
                const std::uint32_t id = w[std::countr_zero(left)];
                const std::uint32_t lanes = lanes_won_by(w, id) & left;
                left &= ~lanes;
                if (id - first_id >= count) continue; // not the run's (unsigned: below too)
                found_.push_back({x0, y, lanes});
                found_id_.push_back(id - first_id);
                ++first_[id - first_id + 1];
            }
        }
    // A counting sort by id, stable: each id's spans stay in tile order.
    for (std::size_t k = 1; k < first_.size(); ++k) first_[k] += first_[k - 1];
    spans_.resize(found_.size());
    std::vector<std::uint32_t>& next = found_id_; // reused: each span's slot
    for (std::size_t i = 0; i < found_.size(); ++i) next[i] = first_[next[i]]++;
    for (std::size_t i = 0; i < found_.size(); ++i) spans_[next[i]] = found_[i];
    // first_[k] now holds where id k's spans end, which is where id k + 1's begin.
    for (std::size_t k = first_.size() - 1; k > 0; --k) first_[k] = first_[k - 1];
    first_[0] = 0;
}

} // namespace brougham::raster::detail
