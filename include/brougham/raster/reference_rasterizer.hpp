#pragma once
// The reference rasterizer: scalar, single-threaded, one sample at a time — the textbook
// version and the oracle the tiled rasterizer must match bit for bit.
//
// The stage list of one draw:
//   vertex stage     every mesh vertex through shader.vertex()            (vertex_stage.hpp)
//   primitive stage  assemble, drop non-finite, clip, snap, cull, set up  (primitive_stage.hpp)
//   raster stage     every sample of the triangle's pixel box: inside all three edges? (below)
//   pixel stage      early depth, shade at the pixel centre, write        (pixel_stage.hpp)
// A frame (begin_frame, draws, end_frame) is drawn into one full-frame framebuffer — the
// outputs' own, or one the rasterizer keeps — cleared to the background at its start and
// resolved into the outputs at its end (raster/resolve.hpp, resolve_outputs).
//
// A rasterizer made with ReferenceRasterHooks (reference_hooks.hpp) runs a course exercise's
// coverage or interpolation function in place of its own raster or pixel stage; without hooks
// (the default) it runs only its own.

#include <memory>
#include <stdexcept>
#include <vector>

#include "brougham/assets/mesh.hpp"
#include "brougham/core/float_environment.hpp"
#include "brougham/core/stopwatch.hpp"
#include "brougham/raster/draw_call.hpp"
#include "brougham/raster/draw_stats.hpp"
#include "brougham/raster/frame_outputs.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/raster/pixel_stage.hpp"
#include "brougham/raster/primitive_stage.hpp"
#include "brougham/raster/reference_hooks.hpp"
#include "brougham/raster/vertex_stage.hpp"

namespace brougham::raster {

class ReferenceRasterizer {
public:
    ReferenceRasterizer() = default;
    explicit ReferenceRasterizer(const ReferenceRasterHooks& hooks)
        : hooks_(hooks) {}

    const ReferenceRasterHooks& hooks() const { return hooks_; }

    // The frame interface of TiledRasterizer. begin_frame clears the frame's framebuffer to
    // spec.background; draws go straight into it; end_frame resolves it into the outputs on
    // the calling thread.
    void begin_frame(const FrameSpec& spec, const FrameOutputs& outputs);
    template <Shader S>
    void draw(const Mesh& mesh, const S& shader, const DrawSettings& settings, DrawStats& stats) {
        if (!frame_) throw std::logic_error("ReferenceRasterizer::draw: no frame begun");
        draw(mesh, shader, settings, *frame_, stats);
    }
    void end_frame(DrawStats& stats);

    // One draw into `fb` as it is.
    template <Shader S>
    void draw(const Mesh& mesh, const S& shader, const DrawSettings& settings, Framebuffer& fb,
              DrawStats& stats) const {
        const IeeeFloatScope ieee; // core/float_environment.hpp
        Stopwatch timer;
        std::vector<ClipVertexOf<S>> vertices(mesh.vertex_count());
        run_vertex_stage(shader, mesh, 0, mesh.vertex_count(), vertices.data());
        stats.ms_vertex += timer.lap_ms();

        const RenderTarget target = RenderTarget::of(fb);
        const Viewport viewport{fb.width(), fb.height()};
        double ms_raster = 0;
        const auto [first, last] = settings.triangles_of(mesh.triangle_count());
        run_primitive_stage(vertices.data(), mesh.indices.data(), first, last, viewport, settings,
                            varyings_read_by(shader), stats, [&](const auto& tri) {
                                Stopwatch raster_timer;
                                if (hooks_.any())
                                    rasterize_with_hooks(hooks_, shader, tri, settings, target,
                                                         stats);
                                else
                                    rasterize(shader, tri, settings, target, stats);
                                ms_raster += raster_timer.lap_ms();
                            });
        stats.ms_clip_setup += timer.lap_ms() - ms_raster;
        stats.ms_raster += ms_raster;
    }

    // Every sample of the pixel box, in scanline order.
    template <Shader S, int N>
    static void rasterize(const S& shader, const SetupTriangle<N>& tri,
                          const DrawSettings& settings, const RenderTarget& target,
                          DrawStats& stats) {
        for (int y = tri.min_y; y <= tri.max_y; ++y)
            for (int x = tri.min_x; x <= tri.max_x; ++x)
                if (const std::uint32_t mask = coverage_mask(tri, x, y, target.samples))
                    shade_pixel(shader, tri, x, y, mask, settings, target, stats.fragments);
    }

private:
    ReferenceRasterHooks hooks_;
    FrameSpec spec_;
    FrameOutputs outputs_;
    Framebuffer* frame_ = nullptr;     // the open frame's framebuffer
    std::unique_ptr<Framebuffer> own_; // kept from frame to frame when outputs have none
};

} // namespace brougham::raster
