// IeeeFloatScope (core/float_environment.hpp): inside it subnormal numbers are kept whatever
// FTZ/DAZ state the calling thread has, the caller gets its state back, and a frame drawn by a
// thread that set FTZ and DAZ has the same bits as one drawn by a thread that did not.

#include "brougham/core/float_environment.hpp"

#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "brougham/raster/reference_rasterizer.hpp"
#include "brougham/raster/tiled_rasterizer.hpp"

namespace brougham {
namespace {

#if defined(__SSE2__)

// Sets FTZ and DAZ on this thread for its lifetime, as a program built with fast-math might.
class FlushingThread {
public:
    FlushingThread()
        : saved_(_mm_getcsr()) {
        _mm_setcsr(saved_ | IeeeFloatScope::flush_to_zero | IeeeFloatScope::denormals_are_zero);
    }
    ~FlushingThread() { _mm_setcsr(saved_); }

private:
    unsigned saved_;
};

// Half the smallest normal float: a subnormal, which FTZ makes 0. `volatile` keeps the compiler
// from folding it at compile time, where no MXCSR applies.
float half_of_smallest_normal() {
    volatile float smallest = std::numeric_limits<float>::min();
    volatile float half = 0.5f;
    return smallest * half;
}

TEST(IeeeFloatScope, KeepsSubnormalsAndRestoresTheCallersState) {
    const FlushingThread flushing;
    EXPECT_EQ(half_of_smallest_normal(), 0.0f) << "FTZ is set on this thread";
    {
        const IeeeFloatScope ieee;
        EXPECT_GT(half_of_smallest_normal(), 0.0f);
        EXPECT_EQ(_mm_getcsr() &
                      (IeeeFloatScope::flush_to_zero | IeeeFloatScope::denormals_are_zero),
                  0u);
    }
    EXPECT_EQ(half_of_smallest_normal(), 0.0f) << "the caller's FTZ is back";
}

// A shader whose colour comes from a subnormal varying: under FTZ/DAZ its interpolation gives
// 0 instead of a tiny positive value, scaled up to something a byte comparison sees.
struct SubnormalShader {
    struct Varyings {
        float tiny;
    };
    raster::ShadedVertex<Varyings> vertex(const raster::VertexAttributes& a) const {
        return {glm::vec4(a.position, 1.0f), {std::numeric_limits<float>::min() / 4}};
    }
    glm::vec4 fragment(const raster::Fragment<Varyings>& f) const {
        const float scaled = f.varyings.tiny * 1e30f;
        return {scaled, scaled, scaled, 1.0f};
    }
};

Mesh one_triangle() {
    Mesh mesh;
    mesh.positions = {{-0.8f, -0.8f, 0.0f}, {0.8f, -0.8f, 0.0f}, {0.0f, 0.8f, 0.0f}};
    mesh.indices = {0, 1, 2};
    return mesh;
}

bool same_colors(const Framebuffer& a, const Framebuffer& b) {
    return std::memcmp(a.colors().data(), b.colors().data(),
                       a.colors().size() * sizeof(glm::vec4)) == 0;
}

TEST(IeeeFloatScope, AFrameDrawnByAFlushingThreadHasTheSameBits) {
    const Mesh mesh = one_triangle();
    const auto draw_tiled = [&](Framebuffer& fb) {
        raster::DrawStats stats;
        raster::TiledRasterizer(2).draw(mesh, SubnormalShader{}, {}, fb, stats);
    };
    const auto draw_reference = [&](Framebuffer& fb) {
        raster::DrawStats stats;
        raster::ReferenceRasterizer().draw(mesh, SubnormalShader{}, {}, fb, stats);
    };
    Framebuffer expected(32, 32, 1);
    draw_reference(expected);
    EXPECT_GT(expected.colors()[16 * 32 + 16].r, 0.0f) << "the centre shows the subnormal";

    const FlushingThread flushing;
    Framebuffer tiled(32, 32, 1), reference(32, 32, 1);
    draw_tiled(tiled);
    draw_reference(reference);
    EXPECT_TRUE(same_colors(tiled, expected));
    EXPECT_TRUE(same_colors(reference, expected));
}

#else

TEST(IeeeFloatScope, NothingToSetOffX86) {
    GTEST_SKIP() << "FTZ and DAZ are x86 MXCSR bits; this build is not for x86";
}

#endif

} // namespace
} // namespace brougham
