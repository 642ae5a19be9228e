// tile_kernels.hpp's kernels, compiled once per SIMD target by Highway: foreach_target.h
// includes this file again for each target with HWY_NAMESPACE set to that target's namespace
// and its instruction set enabled between HWY_BEFORE_NAMESPACE and HWY_AFTER_NAMESPACE only,
// so no code outside those namespaces is compiled for a wider CPU than the baseline. The
// exported functions at the end dispatch to the target chosen at run time (simd_target.hpp).

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/tile_kernels.cpp"
#include <hwy/foreach_target.h> // must come before highway.h

#include <hwy/highway.h>

#include <algorithm>
#include <cstdint>

#include "brougham/raster/detail/tile_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace brougham::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// At most 8 lanes: a coverage block row is 8 pixels (4 lanes twice on 128-bit targets).
using FloatLanes = hn::CappedTag<float, coverage_block>;
using UintLanes = hn::RebindToUnsigned<FloatLanes>;
using IntLanes = hn::RebindToSigned<FloatLanes>;

// Lane i's bit, 1 << i, for turning a row's coverage bits into a lane mask.
alignas(32) constexpr std::uint32_t lane_bits[coverage_block] = {1, 2, 4, 8, 16, 32, 64, 128};

// One triangle's first pass, its values broadcast to lanes once.
class RowDepthTest {
public:
    // Writes `id` into `winners` where a pixel passes, or (null winners) its bit into
    // passed[y − tile.y0] at x − tile.x0.
    RowDepthTest(const DepthPassTriangle& tri, std::uint32_t id, const TileRect& tile,
                 const RenderTarget& target, std::uint32_t* winners, std::uint64_t* passed)
        : tile_(tile)
        , target_(target)
        , winners_(winners)
        , passed_(passed)
        , a_(hn::Set(df_, tri.depth.a))
        , b_(hn::Set(df_, tri.depth.b))
        , c_(hn::Set(df_, tri.depth.c))
        , rx_(hn::Set(df_, tri.reference_x))
        , ry_(hn::Set(df_, tri.reference_y))
        , winner_(hn::Set(du_, id))
        , lane_index_(hn::Iota(di_, 0)) {} // built once: Iota goes through memory

    // Pixels [bx, bx + 8) of row y, `covered` their coverage bits.
    HWY_INLINE void row(int bx, int y, std::uint32_t covered) const {
        const int lanes = int(hn::Lanes(df_));
        const std::size_t first = target_.pixel(bx, y);
        // b·dy, the same in every lane, formed lane-wise as the scalar expression forms it (a
        // scalar int-to-float conversion here would wait on the previous row's vectors).
        const auto cy = hn::Add(hn::ConvertTo(df_, hn::Set(di_, y)), hn::Set(df_, 0.5f));
        const auto bdy = hn::Mul(b_, hn::Sub(cy, ry_));
        const auto zero = hn::Zero(df_), one = hn::Set(df_, 1.0f);
        for (int i = 0; i < coverage_block; i += lanes) {
            const std::uint32_t bits = (covered >> i) & ((1u << lanes) - 1u);
            if (bits == 0) continue;
            const auto covered_u = hn::TestBit(hn::Set(du_, bits), hn::Load(du_, lane_bits));
            const std::size_t at = first + std::size_t(i);

            std::uint32_t* overdraw = target_.overdraw + at;
            hn::StoreU(hn::Sub(hn::LoadU(du_, overdraw), hn::VecFromMask(du_, covered_u)), du_,
                       overdraw); // a true lane is all ones, −1: the count goes up by one

            const auto x = hn::Add(hn::Set(di_, bx + i), lane_index_);
            const auto cx = hn::Add(hn::ConvertTo(df_, x), hn::Set(df_, 0.5f));
            auto depth = hn::Add(hn::Add(hn::Mul(a_, hn::Sub(cx, rx_)), bdy), c_);
            depth = hn::IfThenElse(hn::Lt(depth, zero), zero, depth); // std::max(depth, 0)
            depth = hn::IfThenElse(hn::Lt(one, depth), one, depth);   // std::min(depth, 1)
            float* depths = target_.depths + at;
            const auto old = hn::LoadU(df_, depths);
            const auto passed = hn::And(hn::RebindMask(df_, covered_u), hn::Lt(depth, old));
            hn::StoreU(hn::IfThenElse(passed, depth, old), df_, depths);
            if (winners_) {
                std::uint32_t* won = winners_ + at;
                hn::StoreU(
                    hn::IfThenElse(hn::RebindMask(du_, passed), winner_, hn::LoadU(du_, won)), du_,
                    won);
            } else {
                std::uint8_t passed_bits[8] = {};
                hn::StoreMaskBits(df_, passed, passed_bits);
                passed_[y - tile_.y0] |= std::uint64_t(passed_bits[0]) << (bx + i - tile_.x0);
            }
        }
    }

private:
    using FloatVec = hn::Vec<FloatLanes>;
    using UintVec = hn::Vec<UintLanes>;
    FloatLanes df_;
    UintLanes du_;
    IntLanes di_;
    const TileRect& tile_;
    const RenderTarget& target_;
    std::uint32_t* winners_;
    std::uint64_t* passed_;
    FloatVec a_, b_, c_, rx_, ry_;
    UintVec winner_;
    hn::Vec<IntLanes> lane_index_; // 0, 1, 2, …
};

// Coverage block by block, each covered block row through `test`; returns the fragments.
std::uint64_t test_covered_rows(const DepthPassTriangle& tri, const TileRect& tile,
                                const RenderTarget& target, const RowDepthTest& test) {
    constexpr int block = coverage_block;
    const int x_lo = std::max(tri.min_x, tile.x0), x_hi = std::min(tri.max_x, tile.x1);
    const int y_lo = std::max(tri.min_y, tile.y0), y_hi = std::min(tri.max_y, tile.y1);
    const int first_bx = tile.x0 + ((x_lo - tile.x0) / block) * block;
    std::uint64_t count = 0;
    for (int by = y_lo; by <= y_hi; by += block) {
        const int rows = std::min(block, y_hi - by + 1);
        for (int bx = first_bx; bx <= x_hi; bx += block) {
            const int columns = std::min(block, target.width - bx);
            const int first_column = std::max(x_lo - bx, 0);
            const int last_column = std::min(x_hi - bx, columns - 1);
            const BlockCoverage coverage =
                tri.edges.classify(bx + first_column, by, bx + last_column, by + rows - 1);
            if (coverage == BlockCoverage::none) continue;
            const int width = last_column - first_column + 1;
            const bool full = coverage == BlockCoverage::full;
            const std::uint32_t full_row = ((1u << width) - 1u) << first_column;
            const std::uint64_t mask =
                full ? 0 : tri.edges.coverage_1x(bx, by, first_column, width, rows);
            // Counted once per block: a full block's count is known, a partial one's is one
            // population count (a count per row cost as much as a row's depth test).
            count += full ? std::uint64_t(width * rows) : std::uint64_t(hwy::PopCount(mask));
            for (int row = 0; row < rows; ++row) {
                const std::uint32_t bits =
                    full ? full_row : std::uint32_t(mask >> (block * row)) & 0xFFu;
                if (bits != 0) test.row(bx, by + row, bits);
            }
        }
    }
    return count;
}

void DepthPass1x(const DepthPassTriangle& tri, std::uint32_t id, const TileRect& tile,
                 const RenderTarget& target, std::uint32_t* winners, std::uint64_t* fragments) {
    const RowDepthTest test(tri, id, tile, target, winners, nullptr);
    *fragments += test_covered_rows(tri, tile, target, test);
}

void DepthTest1x(const DepthPassTriangle& tri, const TileRect& tile, const RenderTarget& target,
                 std::uint64_t* passed, std::uint64_t* fragments) {
    const int y_lo = std::max(tri.min_y, tile.y0), y_hi = std::min(tri.max_y, tile.y1);
    for (int y = y_lo; y <= y_hi; ++y) passed[y - tile.y0] = 0;
    const RowDepthTest test(tri, 0, tile, target, nullptr, passed);
    *fragments += test_covered_rows(tri, tile, target, test);
}

} // namespace HWY_NAMESPACE
} // namespace brougham::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace brougham::raster::detail {

HWY_EXPORT(DepthPass1x);
HWY_EXPORT(DepthTest1x);

void depth_test_1x(const DepthPassTriangle& tri, const TileRect& tile, const RenderTarget& target,
                   std::uint64_t* passed, std::uint64_t& fragments) {
    HWY_DYNAMIC_DISPATCH(DepthTest1x)(tri, tile, target, passed, &fragments);
}

void depth_pass_1x(const DepthPassTriangle& tri, std::uint32_t id, const TileRect& tile,
                   const RenderTarget& target, std::uint32_t* winners, std::uint64_t& fragments) {
    HWY_DYNAMIC_DISPATCH(DepthPass1x)(tri, id, tile, target, winners, &fragments);
}

} // namespace brougham::raster::detail
#endif
