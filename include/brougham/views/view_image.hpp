#pragma once
// The picture a debug view draws for people: RGB in [0, 1] per channel, row 0 at the top,
// written raw (round(255·v), no sRGB encode) to PNG.

#include <vector>

#include <glm/vec3.hpp>

namespace brougham {

struct ViewImage {
    int width = 0, height = 0;
    std::vector<glm::vec3> pixels; // width·height, row-major
};

} // namespace brougham
