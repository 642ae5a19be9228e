#pragma once
// One frame of a scene, drawn the way `brougham render` draws each frame of a sequence and
// `brougham check` each frame it compares with a golden: pose, draw, resolve. Both commands
// call these, so a checked frame k is the same image `render --frames k:k` writes.
//
//   pose     scene_at_frame (animation.hpp): keyframes interpolated at time k / fps, a spin
//            advanced step by step from frame 0 (total = local * total, renormalized), so the
//            pose at k does not depend on which frames were drawn before;
//   draw     render_view (views/view.hpp) of the posed scene;
//   resolve  resolve_framebuffer with the posed camera, then the scene's exposure and path.

#include "brougham/image/image.hpp"
#include "brougham/raster/draw_stats.hpp"
#include "brougham/raster/framebuffer.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/views/view.hpp"

namespace brougham {

// Poses `scene` at `frame` (0 ≤ frame < frame_count(scene); a still scene has frame 0 only)
// and draws `view` of it into `fb`; stats accumulate into `stats`. Returns the posed scene,
// which resolve_frame and write_view take.
// A sequence passes one renderer for all its frames.
Scene draw_frame(View view, const Scene& scene, const SceneAssets& assets, SceneRenderer& renderer,
                 int frame, Framebuffer& fb, raster::DrawStats& stats);
Scene draw_frame(View view, const Scene& scene, const SceneAssets& assets,
                 const RenderSettings& settings, int frame, Framebuffer& fb,
                 raster::DrawStats& stats);

// Resolves `fb` into `image` (reusing its buffers) for the posed scene: its camera gives the
// depth and the EXR matrices, its exposure the PNG encode, its file the EXR's scene path.
// threads as resolve_framebuffer.
void resolve_frame(const Framebuffer& fb, const Scene& posed, Image& image, int threads);

} // namespace brougham
