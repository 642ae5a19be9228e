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

#include <span>
#include <string>

#include "brougham/image/image.hpp"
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

// What an output file records about how it was made (its metadata, image.hpp), in this order:
//   Software             "brougham <version>"
//   brougham:rasterizer  "tiled" or "reference" (they give the same bits, docs/design.md §3)
//   brougham:simd        the SIMD target the build was compiled for (core/build_info.hpp)
//   brougham:scene-hash  scene_hash (below): which scene and options drew it
// Nothing that differs between runs of the same render (no time, host or thread count), and
// nothing that differs between frames (two frames of the same picture, a spin's full turn, are
// the same bytes), so a render writes the same bytes every time, and `check` writes the bytes
// `render` does.
ImageMetadata frame_metadata(const RenderSettings& settings, const std::string& scene_hash);

// "fnv1a64:<16 hex digits>" (core/hash.hpp) of what decides the picture besides the meshes and
// textures: the scene file's bytes, each --set override in order, the image size after the
// overrides (--width, --height) and the view. `render --resume` compares it with an output's
// to tell a frame of this scene from one drawn from another (a changed file, other options).
// A mesh or texture changed under an unchanged scene does not change it. Throws Error when the
// scene file cannot be read.
std::string scene_hash(const Scene& scene, std::span<const std::string> overrides, View view);

} // namespace brougham
