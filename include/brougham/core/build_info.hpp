#pragma once
// What this build of brougham was compiled for, as output files record it (their provenance,
// frames/frame_render.hpp). The SIMD target is the instruction set the compiler was allowed to
// use, known at compile time; the project builds for the x86-64 baseline (no -march=native,
// src/CMakeLists.txt), which has SSE2. The kernels Highway dispatches at run time may run at a
// wider set (raster/simd_target.hpp); they give the same bits at every one, so a file records
// the build's target, never the CPU's, and two machines write the same bytes.

namespace brougham {

inline constexpr const char* simd_target =
#if defined(__AVX512F__)
    "x86-64 AVX-512";
#elif defined(__AVX2__)
    "x86-64 AVX2";
#elif defined(__AVX__)
    "x86-64 AVX";
#elif defined(__SSE4_2__)
    "x86-64 SSE4.2";
#elif defined(__x86_64__) && defined(__SSE2__)
    "x86-64 SSE2";
#elif defined(__aarch64__) && defined(__ARM_NEON)
    "AArch64 NEON";
#else
    "unknown";
#endif

} // namespace brougham
