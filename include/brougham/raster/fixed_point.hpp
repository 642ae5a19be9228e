#pragma once
// Window-space fixed point: vertices snap to 1/256 pixel (8 sub-pixel bits), as Direct3D 10
// and Mesa's llvmpipe do.
//
// Range: clipping keeps every vertex within guard_band_pixels of the viewport's centre, and
// viewports are at most 16384 px on a side, so |coordinate| < 2^21 px = 2^29 sub-pixel units.
// Edge-function differences are then < 2^30 and their products < 2^60: int64 is exact with
// room to spare, and no floating point is involved in the inside test.

#include <cstdint>

namespace brougham::raster {

inline constexpr int subpixel_bits = 8;
inline constexpr std::int64_t subpixel_scale = 1 << subpixel_bits; // 256 units per pixel
inline constexpr std::int64_t half_pixel = subpixel_scale / 2;     // pixel centres are at +0.5

// Vertices farther than this from the viewport centre (in pixels) are clipped in x/y before
// snapping. Large enough that x/y clipping almost never happens, small enough for the bound above.
inline constexpr float guard_band_pixels = 1 << 20;

// A window position in sub-pixel units, x right, y down.
struct FixedPoint2 {
    std::int64_t x = 0, y = 0;
};

// Floor division for possibly negative numerators (C++ '/' truncates toward zero).
constexpr std::int64_t floor_div(std::int64_t n, std::int64_t d) {
    const std::int64_t q = n / d;
    return (n % d != 0 && ((n < 0) != (d < 0))) ? q - 1 : q;
}

} // namespace brougham::raster
