#pragma once
// Raw views of sample arrays for the raster loops: a whole framebuffer, or one tile's own
// storage (raster/detail/tile_samples.hpp). Tiles write disjoint pixels, so several threads may
// hold views of one framebuffer without atomics.
//
// Pixel (x, y) of the frame is element (y − origin_y) · stride + (x − origin_x) of the arrays,
// its samples adjacent as in Framebuffer; width and height are the frame's (the viewport), so
// code that clips to the frame's edge reads them, whatever part of the frame the arrays hold.

#include <cstdint>

#include "brougham/raster/framebuffer.hpp"

namespace brougham::raster {

struct RenderTarget {
    glm::vec4* colors = nullptr;
    float* depths = nullptr;
    std::uint32_t* overdraw = nullptr;
    std::uint32_t* object_ids = nullptr;
    int width = 0, height = 0, samples = 1; // the frame
    int origin_x = 0, origin_y = 0;         // the pixel stored first
    int stride = 0;                         // pixels per stored row

    static RenderTarget of(Framebuffer& fb) {
        return {fb.colors().data(),
                fb.depths().data(),
                fb.overdraw().data(),
                fb.object_ids().data(),
                fb.width(),
                fb.height(),
                fb.samples(),
                0,
                0,
                fb.width()};
    }
    std::size_t pixel(int x, int y) const {
        return std::size_t(y - origin_y) * std::size_t(stride) + std::size_t(x - origin_x);
    }
};

} // namespace brougham::raster
