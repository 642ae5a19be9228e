#pragma once
// The sRGB transfer function, as 8-bit output and input see it.
//
// Encoding goes through a table of the 255 decision thresholds between neighbouring codes, so
// every platform and compiler writes the same bytes (a determinism rule, docs/design.md §5):
// for every float x in [0, 1], encode_srgb(x) == round(255 · srgb(x)) with srgb evaluated in
// double (its power through portable::pow, math/portable_math.hpp) and halves rounding up.
// The encode and decode tables are baked at compile time: no start-up work, no libm.

#include <cstddef>
#include <cstdint>
#include <span>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace brougham {

// The sRGB opto-electronic transfer function (IEC 61966-2-1), in double: linear [0, 1] →
// encoded [0, 1], with portable::pow. The reference the tables are built from; not meant for
// per-pixel use.
double srgb_from_linear_exact(double linear);
// Its inverse: encoded [0, 1] → linear [0, 1].
double linear_from_srgb_exact(double encoded);

// One linear value → 8-bit sRGB code. Values clamp to [0, 1] (−inf → 0, +inf → 255); NaN → 0
// (callers that must count NaNs use encode_srgb_pixels).
std::uint8_t encode_srgb(float linear);

// One 8-bit sRGB code → linear value (the exact decode rounded to float).
float decode_srgb(std::uint8_t code);

// Raw (not sRGB) 8-bit quantization for data views: round(255 · clamp(v, 0, 1)), NaN → 0.
std::uint8_t quantize_unorm8(float value);

// The factor 2^stops by which 8-bit outputs scale linear colour before encoding it.
float exposure_scale(float stops);

// How 8-bit outputs turn a float into a code.
enum class PixelEncoding {
    srgb, // the image: linear light, sRGB-encoded
    raw,  // data (depth, normals, heatmaps): the value itself, scaled by 255
};

// Encodes linear RGB pixels into interleaved 8-bit RGB (out.size() == 3 · pixels.size()):
// each component is multiplied by 2^exposure_stops, clamped to [0, 1] and encoded. A NaN
// component (before or after exposure) writes 0. Returns the number of NaN components, for
// `--stats`.
std::size_t encode_pixels(std::span<const glm::vec3> pixels, float exposure_stops,
                          PixelEncoding encoding, std::span<std::uint8_t> out);

// The same for a row of RGBA colours already scaled by `scale` (2^exposure) here: their RGB
// into out (3 bytes each, out.size() == 3 · colors.size()), alpha ignored. The resolve's
// encode of a tile row, one call for the row: a SIMD kernel at the CPU's widest width
// (src/image/srgb_encode_kernel.cpp), with encode_srgb's byte for every component.
std::size_t encode_srgb_rgba(std::span<const glm::vec4> colors, float scale,
                             std::span<std::uint8_t> out);

} // namespace brougham
