#include "brougham/framebuffer.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "brougham/scene.hpp"

namespace brougham {

Framebuffer::Framebuffer(int width, int height, int samples)
    : width_(width)
    , height_(height)
    , samples_(samples) {
    if (width < 1 || height < 1 || width > max_image_side || height > max_image_side)
        throw std::invalid_argument("framebuffer size out of range");
    if (samples != 1 && samples != 4) throw std::invalid_argument("samples must be 1 or 4");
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

void Framebuffer::clear_rows(glm::vec4 color, int y0, int y1) {
    // Colour and depth: fill the band's first row, then copy it row by row (memcpy moves 16 or
    // 32 bytes per instruction; a vec4 fill stores one float at a time). Ids and overdraw are
    // zero bytes: memset.
    const std::size_t row = std::size_t(width_) * std::size_t(samples_);
    glm::vec4* colors = colors_.data() + std::size_t(y0) * row;
    float* depths = depths_.data() + std::size_t(y0) * row;
    std::fill(colors, colors + row, color);
    std::fill(depths, depths + row, 1.0f);
    for (int y = y0 + 1; y < y1; ++y) {
        std::memcpy(colors + std::size_t(y - y0) * row, colors, row * sizeof(glm::vec4));
        std::memcpy(depths + std::size_t(y - y0) * row, depths, row * sizeof(float));
    }
    std::memset(object_ids_.data() + std::size_t(y0) * row, 0,
                std::size_t(y1 - y0) * row * sizeof(std::uint32_t));
    std::memset(overdraw_.data() + std::size_t(y0) * std::size_t(width_), 0,
                std::size_t(y1 - y0) * std::size_t(width_) * sizeof(std::uint32_t));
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
