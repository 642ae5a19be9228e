#pragma once
// The floating-point state brougham computes pixels in: IEEE 754 as the C++ standard assumes
// it — round to nearest even, subnormal numbers kept as results (no flush to zero, FTZ) and read
// as themselves (no denormals-are-zero, DAZ).
//
// On x86 FTZ and DAZ are two bits of each thread's MXCSR register, and nothing stops a program
// that links brougham from setting them (fast-math start-up code, an engine's main thread): a
// thread pool's workers may then inherit them. Under either bit a varying or a depth near zero
// rounds differently, so the bits of an image would depend on who called. Every brougham task
// that computes output values (vertex, set-up, binning, tile, resolve; the reference
// rasterizer's draw) therefore starts inside an IeeeFloatScope, which sets that state and
// gives the caller its own back at the end. It costs two register reads and writes per task.
// On other architectures the scope changes nothing (AArch64's FPCR.FZ is left as it is).

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace brougham {

class IeeeFloatScope {
public:
#if defined(__SSE2__)
    // MXCSR bits: FTZ (bit 15), DAZ (bit 6), rounding control (bits 13–14; 00 is to nearest).
    static constexpr unsigned flush_to_zero = 1u << 15;
    static constexpr unsigned denormals_are_zero = 1u << 6;
    static constexpr unsigned rounding_control = 3u << 13;

    IeeeFloatScope()
        : saved_(_mm_getcsr()) {
        const unsigned ieee = saved_ & ~(flush_to_zero | denormals_are_zero | rounding_control);
        if (ieee != saved_) _mm_setcsr(ieee);
    }
    ~IeeeFloatScope() {
        if (_mm_getcsr() != saved_) _mm_setcsr(saved_);
    }
#else
    IeeeFloatScope() = default;
#endif
    IeeeFloatScope(const IeeeFloatScope&) = delete;
    IeeeFloatScope& operator=(const IeeeFloatScope&) = delete;

private:
#if defined(__SSE2__)
    unsigned saved_;
#endif
};

} // namespace brougham
