#include "brougham/raster/framebuffer.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include <emmintrin.h> // SSE2: part of the x86-64 baseline

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "brougham/image/image.hpp"

namespace brougham {

std::uint64_t Framebuffer::byte_count(int width, int height, int samples) {
    // 64-bit throughout: 16384² pixels × 4 samples × 24 B overflows 32 bits many times.
    const std::uint64_t pixels =
        std::uint64_t(width > 0 ? width : 0) * std::uint64_t(height > 0 ? height : 0);
    const std::uint64_t per_sample = sizeof(glm::vec4) + sizeof(float) + sizeof(std::uint32_t);
    return pixels * std::uint64_t(samples > 0 ? samples : 1) * per_sample +
           pixels * sizeof(std::uint32_t);
}

void check_frame_size(int width, int height, int samples) {
    if (width < 1 || height < 1 || width > max_image_side || height > max_image_side)
        throw std::invalid_argument("frame size out of range");
    if (samples != 1 && samples != 4) throw std::invalid_argument("samples must be 1 or 4");
}

Framebuffer::Framebuffer(int width, int height, int samples)
    : width_(width)
    , height_(height)
    , samples_(samples) {
    check_frame_size(width, height, samples);
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    colors_.resize(pixels * std::size_t(samples));
    depths_.resize(pixels * std::size_t(samples));
    object_ids_.resize(pixels * std::size_t(samples));
    overdraw_.resize(pixels);
    clear(glm::vec4(0.0f));
}

namespace {

// Rows per parallel clear task: fixed, so the split does not depend on the thread count (the
// values written do not depend on it either).
constexpr int rows_per_band = 16;

} // namespace

// Fills [first, first + count) with `value` by non-temporal (streaming) stores: a cleared
// buffer is not read before the raster stage overwrites part of it, so there is no point in
// first reading every cache line of 58 MB (1080p) in, as ordinary stores must. Unaligned
// head and tail elements are stored plainly. Writes values only: no arithmetic, same bytes.
template <class T>
void stream_fill(T* first, std::size_t count, T value) {
    static_assert(16 % sizeof(T) == 0 && sizeof(T) <= 16);
    constexpr std::size_t per_vector = 16 / sizeof(T);
    T* last = first + count;
    while (first != last && reinterpret_cast<std::uintptr_t>(first) % 16 != 0) *first++ = value;
    T pattern[per_vector];
    std::fill_n(pattern, per_vector, value);
    const __m128i vector = _mm_loadu_si128(reinterpret_cast<const __m128i*>(pattern));
    for (; std::size_t(last - first) >= per_vector; first += per_vector)
        _mm_stream_si128(reinterpret_cast<__m128i*>(first), vector);
    while (first != last) *first++ = value;
}

void Framebuffer::clear_rows(glm::vec4 color, int y0, int y1) {
    const std::size_t row = std::size_t(width_) * std::size_t(samples_);
    const std::size_t first = std::size_t(y0) * row, count = std::size_t(y1 - y0) * row;
    stream_fill(colors_.data() + first, count, color);
    stream_fill(depths_.data() + first, count, 1.0f);
    stream_fill(object_ids_.data() + first, count, std::uint32_t(0));
    stream_fill(overdraw_.data() + std::size_t(y0) * std::size_t(width_),
                std::size_t(y1 - y0) * std::size_t(width_), std::uint32_t(0));
    _mm_sfence(); // streaming stores are weakly ordered: publish them before the band is done
}

void Framebuffer::clear(glm::vec4 color, int threads) {
    const int bands = (height_ + rows_per_band - 1) / rows_per_band;
    const auto band = [&](int b) {
        clear_rows(color, b * rows_per_band, std::min(height_, (b + 1) * rows_per_band));
    };
    if (threads == 1) {
        for (int b = 0; b < bands; ++b) band(b);
        return;
    }
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute([&] { tbb::parallel_for(0, bands, band); });
}

} // namespace brougham
