#pragma once
// A draw's loops that run at the CPU's width, compiled once per instruction-set tier, the tier
// chosen at run time with the SIMD target in use (raster/simd_target.hpp: BROUGHAM_SIMD
// forces it):
//   shade_vertices  one chunk of the vertex stage (vertex_stage.hpp);
//   set_up          one primitive-stage range: its triangles assembled (their vertices shaded
//                   there when the mesh's vertices each serve one triangle), clipped, set up
//                   and packed into the range's record (primitive_stage.hpp,
//                   packed_triangle.hpp);
//   rasterize       every binned triangle of a tile (tile_raster.hpp's rasterize_in_tile);
//   shade_won       deferred shading's second pass over them (shade_won_in_tile_1x).
//
//   tier       SIMD targets               span width (raster/shader.hpp)
//   baseline   scalar, ssse3, sse4        4 lanes: SSE2, the x86-64 baseline
//   avx2       avx2                       8 lanes, AVX2
//   avx512     avx512 and better          8 lanes, AVX-512 (VL: 32 registers, masked forms)
//
// Each tier's loop is a function of its own name (AtTier below) with GCC's `target` attribute
// and `flatten`: everything it calls is inlined into it — set-up, the tile raster, the pixel
// stage and the shader's `vertex`, `fragment` and `fragment_span`, a program's own shaders as
// much as the built-in ones — and compiled there with that tier's instructions (set-up's plane
// fits, for one, become 8 doubles wide at AVX-512). Nothing else is: a function that stays out of
// line (a kernel of tile_kernels.hpp, a library call) is the baseline's, so no code a baseline
// CPU runs holds a wider instruction, and no two tiers share a symbol the linker could mix up.
// Compilers contract nothing (-ffp-contract=off) and FloatLanes computes lane-wise IEEE
// operations only, so every tier gives the same bits
// (TiledRasterizerIdentity.EverySimdTargetGivesTheReferenceBits).

#include <cstddef>
#include <cstdint>

#include "brougham/assets/mesh.hpp"
#include "brougham/raster/clip_vertex.hpp"
#include "brougham/raster/detail/frame_arena.hpp"
#include "brougham/raster/detail/packed_triangle.hpp"
#include "brougham/raster/detail/tile_raster.hpp"
#include "brougham/raster/draw_call.hpp"
#include "brougham/raster/primitive_stage.hpp"
#include "brougham/raster/shader.hpp"
#include "brougham/raster/triangle_setup.hpp"
#include "brougham/raster/vertex_stage.hpp"

namespace brougham::raster::detail {

enum class SpanTier { baseline, avx2, avx512 };

// The tier of the SIMD target in use (defined in simd_target.cpp).
SpanTier span_tier_in_use();

// One primitive-stage range of a draw: triangles [first, last) of the mesh, their clip
// vertices from `vertices` (the vertex stage's output) or, when that is null, shaded as they
// are assembled.
template <Shader S, int N>
struct RangeSetUp {
    const S& shader;
    const Mesh& mesh;
    const ClipVertex<N>* vertices;
    std::size_t first, last;
    Viewport viewport;
    const DrawSettings& settings;
    VaryingMask fit;
    const PackedLayout& layout;
};

template <Shader S, int N>
void set_up_range(const RangeSetUp<S, N>& job, RangeRecord& range) {
    // Room for every triangle up front: growing by doubling would copy them again. (A clipped
    // triangle may fan into several; that rare case grows.)
    range.start(job.layout.bytes, job.last - job.first);
    const auto keep = [&](const SetupTriangle<N>& tri) { pack(tri, job.layout, range.push()); };
    if (job.vertices)
        run_primitive_stage(job.vertices, job.mesh.indices.data(), job.first, job.last,
                            job.viewport, job.settings, job.fit, range.stats, keep);
    else
        run_primitive_stage_of<N>(
            [&](std::uint32_t i) { return shade_vertex(job.shader, job.mesh, i); },
            job.mesh.indices.data(), job.first, job.last, job.viewport, job.settings, job.fit,
            range.stats, keep);
}

// The triangles of one range binned into one tile, in bin order.
struct BinnedTriangles {
    const RangeRecord* range;
    const PackedLayout* layout;
    const std::uint32_t* first;
    const std::uint32_t* last;
};

// Calls f(tri) for every binned triangle in bin order, each unpacked over one set-up triangle
// whose unread planes stay zero (raster/detail/packed_triangle.hpp).
template <int N, class F>
void for_each_unpacked(const BinnedTriangles& bin, F&& f) {
    SetupTriangle<N> tri{};
    for (const std::uint32_t* t = bin.first; t != bin.last; ++t) {
        unpack(bin.range->record(*t), *bin.layout, tri);
        f(tri);
    }
}

template <int W, Shader S, int N>
void rasterize_binned(const S& shader, const DrawSettings& settings, const BinnedTriangles& bin,
                      TileTask& task) {
    for_each_unpacked<N>(bin, [&](const SetupTriangle<N>& tri) {
        rasterize_in_tile<W>(shader, tri, task.rect, settings, task.target, task.fragments);
    });
}

// Deferred shading's second pass: each triangle takes the id task.next_id++, as in the first.
template <int W, Shader S, int N>
void shade_won_binned(const S& shader, const DrawSettings& settings, const BinnedTriangles& bin,
                      TileTask& task) {
    for_each_unpacked<N>(bin, [&](const SetupTriangle<N>& tri) {
        shade_won_in_tile_1x<W>(shader, tri, task.won->of(task.next_id++), settings, task.target);
    });
}

template <Shader S, int N>
struct TierLoops {
    using ShadeVertices = void (*)(const S&, const Mesh&, std::size_t, std::size_t, ClipVertex<N>*);
    using SetUp = void (*)(const RangeSetUp<S, N>&, RangeRecord&);
    using Loop = void (*)(const S&, const DrawSettings&, const BinnedTriangles&, TileTask&);
    ShadeVertices shade_vertices;
    SetUp set_up;
    Loop rasterize;
    Loop shade_won;
};

// `Loop` compiled as a function of each tier's own name with that tier's instructions, and
// everything it calls inlined into it. A function attribute cannot be a template argument, so
// each tier is one member here, and the loop is the template argument.
template <auto Loop, class = decltype(Loop)>
struct AtTier;
template <auto Loop, class... Args>
struct AtTier<Loop, void (*)(Args...)> {
    [[gnu::flatten]] static void baseline(Args... args) { Loop(args...); }
#if defined(__x86_64__)
    [[gnu::target("avx2"), gnu::flatten]] static void avx2(Args... args) {
        Loop(args...);
    }
    [[gnu::target("avx2,avx512f,avx512vl,avx512bw,avx512dq"), gnu::flatten]] static void
    avx512(Args... args) {
        Loop(args...);
    }
#endif
};

// The loops of `tier` (on other architectures than x86-64, the baseline's for every tier).
template <Shader S, int N>
TierLoops<S, N> tier_loops_for(SpanTier tier) {
#if defined(__x86_64__)
    switch (tier) {
    case SpanTier::avx512:
        return {AtTier<&run_vertex_stage<S>>::avx512, AtTier<&set_up_range<S, N>>::avx512,
                AtTier<&rasterize_binned<8, S, N>>::avx512,
                AtTier<&shade_won_binned<8, S, N>>::avx512};
    case SpanTier::avx2:
        return {AtTier<&run_vertex_stage<S>>::avx2, AtTier<&set_up_range<S, N>>::avx2,
                AtTier<&rasterize_binned<8, S, N>>::avx2, AtTier<&shade_won_binned<8, S, N>>::avx2};
    case SpanTier::baseline:
        break;
    }
#endif
    (void)tier;
    return {AtTier<&run_vertex_stage<S>>::baseline, AtTier<&set_up_range<S, N>>::baseline,
            AtTier<&rasterize_binned<4, S, N>>::baseline,
            AtTier<&shade_won_binned<4, S, N>>::baseline};
}

} // namespace brougham::raster::detail
