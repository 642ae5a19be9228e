#pragma once
// Debug views: the framebuffer's data drawn for people or written raw for programs.
//
//   overdraw  one byte per pixel: the number of fragments that passed coverage (culling
//             applied, no depth test), saturating at 255 — the value *is* the count;
//   depth     grey per pixel for people: the nearest drawn depth mapped from the scene's
//             nearest (255) to its farthest (64) drawn point, background 0 (llvmpipe_ref's
//             convention); raw, not sRGB-encoded;
//   normals   rendered with the normals shader, (n + 1) / 2 written raw.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "brougham/framebuffer.hpp"
#include "brougham/image.hpp"

namespace brougham {

enum class View { shaded, depth, normals, overdraw };

std::vector<std::uint8_t> overdraw_view(const Framebuffer& fb);

// From a resolved image's planar depth; values in [0, 1] for a raw 8-bit write.
std::vector<glm::vec3> depth_view(const Image& image);

} // namespace brougham
