#include "brougham/debug_views.hpp"

#include <algorithm>
#include <cmath>

namespace brougham {

std::vector<std::uint8_t> overdraw_view(const Framebuffer& fb) {
    std::vector<std::uint8_t> counts(fb.overdraw().size());
    std::transform(fb.overdraw().begin(), fb.overdraw().end(), counts.begin(),
                   [](std::uint32_t c) { return std::uint8_t(std::min<std::uint32_t>(c, 255)); });
    return counts;
}

std::vector<glm::vec3> depth_view(const Image& image) {
    float nearest = INFINITY, farthest = -INFINITY;
    for (const float d : image.depth)
        if (std::isfinite(d)) nearest = std::min(nearest, d), farthest = std::max(farthest, d);
    const float span = farthest > nearest ? farthest - nearest : 1.0f;
    std::vector<glm::vec3> grey(image.depth.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i < image.depth.size(); ++i) {
        if (!std::isfinite(image.depth[i])) continue;
        const float t = (image.depth[i] - nearest) / span; // 0 nearest, 1 farthest
        grey[i] = glm::vec3((255.0f - 191.0f * t) / 255.0f);
    }
    return grey;
}

} // namespace brougham
