#pragma once
// The overdraw views: how many fragments passed coverage at each pixel (culling applied, no
// depth test), counted by the rasterizers in Framebuffer::overdraw().
//
//   overdraw       one byte per pixel, saturating at 255: the value *is* the count;
//   overdraw-heat  the same counts in false colour, with a legend strip of heat_legend_height
//                  rows below the image: cell k (columns [k·W/L, (k+1)·W/L), L = heat_levels) is
//                  filled with overdraw_heat_color(k) and labelled k (the last cell "9+").

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "brougham/raster/framebuffer.hpp"
#include "brougham/views/view_image.hpp"

namespace brougham {

std::vector<std::uint8_t> overdraw_view(const Framebuffer& fb);

// Counts 0 … heat_levels − 2 each have their own colour; the last one stands for
// heat_levels − 1 and more. Distinct steps rather than a smooth ramp, so that a count can be
// read off the legend exactly.
inline constexpr int heat_levels = 10;
inline constexpr int heat_legend_height = 16;
glm::vec3 overdraw_heat_color(std::uint32_t count);
ViewImage overdraw_heat_view(const Framebuffer& fb); // fb.height() + heat_legend_height rows

} // namespace brougham
