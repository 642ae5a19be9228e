#pragma once
// The SIMD instruction set brougham's dispatched kernels run at (raster/detail/
// tile_kernels.hpp, and the resolve's sRGB encode, src/image/srgb_encode_kernel.cpp: Highway's
// choice is process-wide), and with it the tier of a draw's vertex, set-up and tile loops
// (raster/detail/tier_loops.hpp, fixed per draw when the draw is recorded). Each kernel is
// compiled once per target by Google Highway, in one binary built for the x86-64 baseline, and the
// best target the CPU has is chosen at run time. Every target gives the same bits: the kernels use
// only lane operations that IEEE 754 defines exactly (no FMA, no approximate reciprocal, no
// width-dependent reduction), in the scalar code's order, so the choice changes speed, never an
// image.
//
// Target names: "scalar" (Highway's EMU128: plain C++ over four lanes), "ssse3", "sse4",
// "avx2", "avx512" (AVX-512 F, BW, DQ and VL), "avx512-dl" (with VNNI and friends); other
// architectures' targets by Highway's name in lower case. The environment variable
// BROUGHAM_SIMD forces one for the command line (README.md); `--stats` reports the one in use.

#include <string>
#include <string_view>
#include <vector>

namespace brougham::raster {

// The targets this build has and this CPU runs, best first.
std::vector<std::string> available_simd_targets();

// The target the kernels run at now.
std::string simd_target_in_use();

// Makes the kernels run at `name`, one of available_simd_targets(); "best" (or "") chooses the
// best again. Throws std::invalid_argument naming the available targets for any other name,
// and leaves the target as it was.
// Process-wide, as Highway's dispatch is: call it before drawing, not while a frame is drawn.
void use_simd_target(std::string_view name);

} // namespace brougham::raster
