#include "brougham/framebuffer.hpp"

#include <algorithm>
#include <stdexcept>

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

void Framebuffer::clear(glm::vec4 color) {
    std::fill(colors_.begin(), colors_.end(), color);
    std::fill(depths_.begin(), depths_.end(), 1.0f);
    std::fill(object_ids_.begin(), object_ids_.end(), 0u);
    std::fill(overdraw_.begin(), overdraw_.end(), 0u);
}

} // namespace brougham
