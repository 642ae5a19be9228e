#pragma once
// Where a pixel's samples are, in sub-pixel units from its top-left corner.
//
// 1×: the pixel centre (0.5, 0.5). 4×: the standard rotated grid (D3D/Vulkan standard
// pattern): (0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875).

#include <array>
#include <span>

#include "brougham/raster/fixed_point.hpp"

namespace brougham::raster {

inline constexpr std::array<FixedPoint2, 1> samples_1x{{{128, 128}}};
inline constexpr std::array<FixedPoint2, 4> samples_4x{
    {{96, 32}, {224, 96}, {32, 160}, {160, 224}}};

inline std::span<const FixedPoint2> sample_pattern(int samples) {
    return samples == 4 ? std::span<const FixedPoint2>(samples_4x)
                        : std::span<const FixedPoint2>(samples_1x);
}

} // namespace brougham::raster
