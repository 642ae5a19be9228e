#pragma once
// The depth view for people: grey per pixel, the nearest drawn depth mapped from the scene's
// nearest drawn point (255) to its farthest (64), background 0 — the convention of the
// llvmpipe reference harness bench/compare_llvmpipe.py drives, so the two can be compared by
// eye. Raw, not sRGB-encoded.

#include <vector>

#include <glm/vec3.hpp>

#include "brougham/image/image.hpp"

namespace brougham {

// From a resolved image's planar depth; values in [0, 1] for a raw 8-bit write.
std::vector<glm::vec3> depth_view(const Image& image);

} // namespace brougham
