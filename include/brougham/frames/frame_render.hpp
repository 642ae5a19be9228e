#pragma once
// One frame of a scene, drawn the way `brougham render` draws each frame of a sequence and
// `brougham check` each frame it compares with a golden: pose, then draw and resolve. Both
// commands call these, so a checked frame k is the same image `render --frames k:k` writes.
//
//   pose     scene_at_frame (animation.hpp): keyframes interpolated at time k / fps, a spin
//            advanced step by step from frame 0 (total = local * total, renormalized), so the
//            pose at k does not depend on which frames were drawn before;
//   draw     render_view (views/view.hpp) of the posed scene, resolved as its tiles are drawn
//            into the buffers the caller gives (the posed camera gives the image's depth and
//            matrices, the scene's exposure the rgb8 bytes); the image also gets the
//            exposure and the scene's path, for the files written from it.

#include "brougham/raster/draw_stats.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "brougham/views/view.hpp"

namespace brougham {

// Poses `scene` at `frame` (0 ≤ frame < frame_count(scene); a still scene has frame 0 only)
// and draws `view` of it into `buffers`; stats accumulate into `stats`. Returns the posed
// scene, which write_view takes. A sequence passes one renderer for all its frames.
Scene draw_frame(View view, const Scene& scene, const SceneAssets& assets, SceneRenderer& renderer,
                 int frame, const FrameBuffers& buffers, raster::DrawStats& stats);

} // namespace brougham
