// The depth view: the resolved planar depth as grey for people.
#include "brougham/views/depth_view.hpp"

#include <algorithm>
#include <cmath>

namespace brougham {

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
