#pragma once
// A frame with no fragments at all is almost always a mistake in the scene, not a picture: the
// render warns (an error under --strict) and names the likely cause, looked for in this order
// on the posed scene:
//   - no object has a triangle;
//   - the camera is inside the world-space bounds of an object (inside a closed mesh every
//     triangle faces away and is culled);
//   - every object lies behind the camera, or nearer than camera.near;
//   - every triangle that reached set-up was culled (they face away: a reversed winding, or a
//     mirroring scale; cull = "none" draws both sides);
//   - otherwise everything is outside the camera's view.

#include <string>

#include "brougham/raster/draw_stats.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"

namespace brougham {

// True when the frame's draws produced no fragment (`frame_stats` counts that frame only).
inline bool frame_is_empty(const raster::DrawStats& frame_stats) {
    return frame_stats.fragments == 0;
}

// The cause above, as the end of a sentence: "the camera is inside the bounds of object.0
// (cube.obj)".
std::string empty_frame_cause(const Scene& posed, const SceneAssets& assets,
                              const raster::DrawStats& frame_stats);

} // namespace brougham
