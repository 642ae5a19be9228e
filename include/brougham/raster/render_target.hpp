#pragma once
// Raw views of a framebuffer's arrays for the raster loops. Tiles write disjoint pixels, so
// several threads may hold one RenderTarget without atomics.

#include <cstdint>

#include "brougham/raster/framebuffer.hpp"

namespace brougham::raster {

struct RenderTarget {
    glm::vec4* colors = nullptr;
    float* depths = nullptr;
    std::uint32_t* overdraw = nullptr;
    std::uint32_t* object_ids = nullptr;
    int width = 0, height = 0, samples = 1;

    static RenderTarget of(Framebuffer& fb) {
        return {
            fb.colors().data(), fb.depths().data(), fb.overdraw().data(), fb.object_ids().data(),
            fb.width(),         fb.height(),        fb.samples()};
    }
    std::size_t pixel(int x, int y) const {
        return std::size_t(y) * std::size_t(width) + std::size_t(x);
    }
};

} // namespace brougham::raster
