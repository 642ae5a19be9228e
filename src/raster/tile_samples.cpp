#include "brougham/raster/detail/tile_samples.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace brougham::raster {

void FrameCarry::prepare(const FrameSpec& spec) {
    const std::size_t samples =
        std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.samples);
    depths_.resize(samples);
    colors_.resize(spec.samples > 1 ? samples : 0);
}

RenderTarget TileSamples::view(const TileRect& rect, const FrameSpec& spec) {
    const std::size_t samples = std::size_t(tile_size) * tile_size * std::size_t(spec.samples);
    if (colors_.size() < samples) {
        colors_.resize(samples);
        depths_.resize(samples);
        since_.resize(samples);
        ids_.resize(samples);
        overdraw_.resize(std::size_t(tile_size) * tile_size);
        winners_.resize(std::size_t(tile_size) * tile_size);
    }
    return {colors_.data(), depths_.data(), overdraw_.data(), ids_.data(), spec.width,
            spec.height,    spec.samples,   rect.x0,          rect.y0,     tile_size};
}

std::uint32_t TileSamples::take_ids(std::uint64_t count) {
    if (count >= std::uint64_t(UINT32_MAX - next_id_)) {
        std::fill(winners_.begin(), winners_.end(), 0u);
        next_id_ = 1;
    }
    const std::uint32_t first = next_id_;
    next_id_ += std::uint32_t(count);
    return first;
}

namespace {

// Calls f(in, out, count) for each row of `rect`: the row's first sample in the view and in
// a full frame of the view's size, and its samples.
template <class F>
void for_each_row(const RenderTarget& view, const TileRect& rect, F&& f) {
    const std::size_t n = std::size_t(view.samples);
    const std::size_t count = std::size_t(rect.x1 - rect.x0 + 1) * n;
    for (int y = rect.y0; y <= rect.y1; ++y)
        f(view.pixel(rect.x0, y) * n,
          (std::size_t(y) * std::size_t(view.width) + std::size_t(rect.x0)) * n, count);
}

} // namespace

void TileSamples::fill(const RenderTarget& view, const TileRect& rect, glm::vec4 background) {
    const std::size_t columns = std::size_t(rect.x1 - rect.x0 + 1);
    for_each_row(view, rect, [&](std::size_t in, std::size_t, std::size_t count) {
        std::fill_n(view.colors + in, count, background);
        std::fill_n(view.depths + in, count, 1.0f);
        std::fill_n(view.object_ids + in, count, std::uint32_t(0));
        std::fill_n(view.overdraw + in / std::size_t(view.samples), columns, std::uint32_t(0));
    });
}

void TileSamples::load(const RenderTarget& view, const TileRect& rect, const Framebuffer& fb) {
    const std::size_t columns = std::size_t(rect.x1 - rect.x0 + 1);
    const std::size_t n = std::size_t(view.samples);
    for_each_row(view, rect, [&](std::size_t in, std::size_t out, std::size_t count) {
        std::memcpy(view.colors + in, fb.colors().data() + out, count * sizeof(glm::vec4));
        std::memcpy(view.depths + in, fb.depths().data() + out, count * sizeof(float));
        std::memcpy(view.object_ids + in, fb.object_ids().data() + out,
                    count * sizeof(std::uint32_t));
        std::memcpy(view.overdraw + in / n, fb.overdraw().data() + out / n,
                    columns * sizeof(std::uint32_t));
    });
}

void TileSamples::load(const RenderTarget& view, const TileRect& rect, FrameCarry& carry) {
    const std::size_t columns = std::size_t(rect.x1 - rect.x0 + 1);
    const std::size_t n = std::size_t(view.samples);
    for_each_row(view, rect, [&](std::size_t in, std::size_t out, std::size_t count) {
        std::memcpy(view.depths + in, carry.depths().data() + out, count * sizeof(float));
        if (n > 1)
            std::memcpy(view.colors + in, carry.colors().data() + out, count * sizeof(glm::vec4));
        else
            std::memcpy(since_.data() + in, carry.depths().data() + out, count * sizeof(float));
        std::fill_n(view.object_ids + in, count, std::uint32_t(0));
        std::fill_n(view.overdraw + in / n, columns, std::uint32_t(0));
    });
}

void TileSamples::store(const RenderTarget& view, const TileRect& rect, FrameCarry& carry) {
    const std::size_t n = std::size_t(view.samples);
    for_each_row(view, rect, [&](std::size_t in, std::size_t out, std::size_t count) {
        std::memcpy(carry.depths().data() + out, view.depths + in, count * sizeof(float));
        if (n > 1)
            std::memcpy(carry.colors().data() + out, view.colors + in, count * sizeof(glm::vec4));
    });
}

} // namespace brougham::raster
