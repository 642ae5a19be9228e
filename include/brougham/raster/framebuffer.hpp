#pragma once
// The render target: per-sample linear colour and depth, plus a per-pixel overdraw counter.
//
// Storage is pixel-major with the samples of one pixel adjacent:
//   sample (x, y, s) lives at index (y · width + x) · samples + s, row 0 at the top.
// The sample count is part of the framebuffer, not of the code that fills it, so 4× MSAA
// uses the same type. Depth is window z in [0, 1], cleared to 1; the depth test is `less`, so
// a sample with depth < 1 is exactly a sample some triangle has drawn.

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

namespace brougham {

// Throws std::invalid_argument unless width and height are in [1, max_image_side] and samples
// is 1 or 4: the frames the rasterizers draw (set-up's fixed-point bound, raster/fixed_point.hpp,
// takes the size).
void check_frame_size(int width, int height, int samples);

class Framebuffer {
public:
    // samples is 1 or 4; width and height in [1, max_image_side]. Throws std::invalid_argument
    // otherwise.
    Framebuffer(int width, int height, int samples);

    int width() const { return width_; }
    int height() const { return height_; }
    int samples() const { return samples_; }

    // Bytes the buffers of a width × height framebuffer with `samples` per pixel hold: per
    // sample its colour, depth and object id, per pixel its overdraw count. What the memory
    // budget counts before one is allocated.
    static std::uint64_t byte_count(int width, int height, int samples);

    std::size_t sample_index(int x, int y, int s) const {
        return (std::size_t(y) * std::size_t(width_) + std::size_t(x)) * std::size_t(samples_) +
               std::size_t(s);
    }
    std::size_t pixel_index(int x, int y) const {
        return std::size_t(y) * std::size_t(width_) + std::size_t(x);
    }

    // Every sample to `color`, depth 1 and object id 0; overdraw to 0. Row bands are cleared
    // in parallel on `threads` threads (≤ 0: all cores; 1: the calling thread); the values do
    // not depend on the thread count.
    void clear(glm::vec4 color, int threads = 1);

    std::vector<glm::vec4>& colors() { return colors_; }
    const std::vector<glm::vec4>& colors() const { return colors_; }
    std::vector<float>& depths() { return depths_; }
    const std::vector<float>& depths() const { return depths_; }

    // Fragments per pixel that passed coverage (after culling, before the depth test): the
    // watertightness instrument behind `--view overdraw`.
    std::vector<std::uint32_t>& overdraw() { return overdraw_; }
    const std::vector<std::uint32_t>& overdraw() const { return overdraw_; }

    // Which object drew each sample (0 where none): for the object_id AOV and coverage.
    std::vector<std::uint32_t>& object_ids() { return object_ids_; }
    const std::vector<std::uint32_t>& object_ids() const { return object_ids_; }

private:
    void clear_rows(glm::vec4 color, int y0, int y1); // rows [y0, y1)

    int width_, height_, samples_;
    std::vector<glm::vec4> colors_;
    std::vector<float> depths_;
    std::vector<std::uint32_t> overdraw_;
    std::vector<std::uint32_t> object_ids_;
};

} // namespace brougham
