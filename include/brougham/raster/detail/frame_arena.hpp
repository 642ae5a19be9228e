#pragma once
// The memory a frame records its draws into until a pass rasterizes them
// (raster/tiled_rasterizer.hpp):
//
//   draw records  each draw's shader, settings and raster loop behind one type-erased
//                 interface (RecordedDraw), bump-allocated in blocks and destroyed when the
//                 pass that reads them ends. The type erasure sits at the boundary between a
//                 draw and a tile: inside RecordedDraw::rasterize the shader is a template
//                 parameter again, so no per-fragment call is indirect;
//   ranges        each fixed range of a draw's triangles: its set-up triangles, packed in place
//                 in storage of its own (raster/detail/packed_triangle.hpp), and its tile bins
//                 (RangeRecord).
// Blocks and ranges are kept when a pass ends and reused by the next (and by the next frame),
// so a steady frame faults no page in; bytes() is what the arena holds, and the rasterizer
// runs a pass before a batch of ranges would take it over its budget.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include "brougham/raster/detail/tile_bins.hpp"
#include "brougham/raster/detail/tile_grid.hpp"
#include "brougham/raster/detail/won_spans.hpp"
#include "brougham/raster/draw_stats.hpp"
#include "brougham/raster/render_target.hpp"

namespace brougham::raster {

// The packed set-up triangles of one range of one draw (raster/detail/packed_triangle.hpp),
// in submission order, and their tile bins.
class RangeRecord {
public:
    // Empties the range for records of `record_bytes` each, with room for `expected` of them.
    void start(std::size_t record_bytes, std::size_t expected) {
        record_bytes_ = record_bytes;
        count_ = 0;
        reserve(expected * record_bytes);
        stats = DrawStats{};
    }
    // Room for one more record at the end, for the caller to write.
    std::byte* push() {
        const std::size_t used = std::size_t(count_) * record_bytes_;
        if (used + record_bytes_ > capacity_) reserve(2 * (used + record_bytes_));
        ++count_;
        return storage_.get() + used;
    }
    const std::byte* record(std::uint32_t i) const {
        return storage_.get() + std::size_t(i) * record_bytes_;
    }
    std::uint32_t size() const { return count_; }
    std::size_t bytes() const { return capacity_ + bins.bytes(); }

    TileBins bins; // per tile: indices of records
    DrawStats stats;

private:
    // Keeps the records already there.
    void reserve(std::size_t bytes) {
        if (bytes <= capacity_) return;
        std::unique_ptr<std::byte[]> larger(new std::byte[bytes]);
        if (count_ > 0) std::memcpy(larger.get(), storage_.get(), capacity_);
        storage_ = std::move(larger);
        capacity_ = bytes;
    }

    std::unique_ptr<std::byte[]> storage_;
    std::size_t capacity_ = 0;
    std::size_t record_bytes_ = 0;
    std::uint32_t count_ = 0;
};

// A tile task's view of its tile while the bins for it are rasterized.
struct TileTask {
    TileRect rect;
    RenderTarget target;              // the tile's own samples (raster/detail/tile_samples.hpp)
    std::uint32_t* winners = nullptr; // per pixel, for deferred shading (tile_raster.hpp)
    const detail::WonSpans* won = nullptr; // the winners sorted by triangle, for its second pass
    std::uint32_t next_id = 0;             // the id of the next triangle a deferred pass takes
    std::uint64_t fragments = 0;
};

// One recorded draw: whatever rasterizes its triangles inside a tile.
class RecordedDraw {
public:
    explicit RecordedDraw(bool discards)
        : discards_(discards) {}
    virtual ~RecordedDraw() = default;

    // Whether its shader may discard (may_discard, raster/shader.hpp): then it is rasterized
    // at once, never deferred.
    bool discards() const { return discards_; }

    // The triangles of `range` binned into tile `tile`, in order, into the tile's samples.
    virtual void rasterize(const RangeRecord& range, int tile, TileTask& task) const = 0;
    // Deferred shading at 1× (tile_raster.hpp): the first pass over the same triangles (each
    // takes the id task.next_id++), then the second, started again from the first pass's ids.
    virtual void depth_pass(const RangeRecord& range, int tile, TileTask& task) const = 0;
    virtual void shade_pass(const RangeRecord& range, int tile, TileTask& task) const = 0;

private:
    bool discards_;
};

class FrameArena {
public:
    FrameArena() = default;
    FrameArena(const FrameArena&) = delete;
    FrameArena& operator=(const FrameArena&) = delete;
    ~FrameArena() { reset(); }

    // A draw record, alive until reset().
    template <class T, class... Args>
    T& make(Args&&... args) {
        static_assert(std::is_base_of_v<RecordedDraw, T>);
        void* place = allocate(sizeof(T), alignof(T));
        T* record = new (place) T(std::forward<Args>(args)...);
        records_.push_back(record);
        return *record;
    }

    // The next unused range (its storage kept from earlier passes).
    RangeRecord& next_range() {
        if (ranges_used_ == ranges_.size()) ranges_.push_back(std::make_unique<RangeRecord>());
        return *ranges_[ranges_used_++];
    }

    // Bytes held by what has been recorded since the last reset.
    std::size_t bytes() const {
        std::size_t total = 0;
        for (std::size_t b = 0; b < block_ && b < blocks_.size(); ++b) total += blocks_[b].size;
        total += offset_;
        for (std::size_t r = 0; r < ranges_used_; ++r) total += ranges_[r]->bytes();
        return total;
    }

    // Destroys the records (newest first) and frees every block and range for reuse.
    void reset() {
        for (auto r = records_.rbegin(); r != records_.rend(); ++r) (*r)->~RecordedDraw();
        records_.clear();
        block_ = 0;
        offset_ = 0;
        ranges_used_ = 0;
    }

private:
    static constexpr std::size_t block_bytes = 64 * 1024;

    struct Block {
        std::unique_ptr<std::byte[]> data;
        std::size_t size = 0;
    };

    void* allocate(std::size_t size, std::size_t align) {
        for (;;) {
            if (block_ < blocks_.size()) {
                const std::size_t start = (offset_ + align - 1) / align * align;
                if (start + size <= blocks_[block_].size) {
                    offset_ = start + size;
                    return blocks_[block_].data.get() + start;
                }
                ++block_;
                offset_ = 0;
                continue;
            }
            const std::size_t bytes = size + align > block_bytes ? size + align : block_bytes;
            blocks_.push_back({std::unique_ptr<std::byte[]>(new std::byte[bytes]), bytes});
        }
    }

    std::vector<Block> blocks_;
    std::size_t block_ = 0, offset_ = 0; // the block being filled and its first free byte
    std::vector<RecordedDraw*> records_;
    std::vector<std::unique_ptr<RangeRecord>> ranges_;
    std::size_t ranges_used_ = 0;
};

} // namespace brougham::raster
