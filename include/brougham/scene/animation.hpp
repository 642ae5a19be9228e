#pragma once
// Animation: each object's pose at frame f (time f / fps).
//
// Keyframes: each channel (position, orientation, scale) is interpolated between the two
// keyframes that set it around the time — lerp for position and scale, slerp (shortest arc)
// for orientation — and held before the first and after the last.
// Spin: the tutorial's incremental update, one step per frame from frame 0:
//   total = local * total   (local = one frame's rotation about the world axis)
// renormalizing when |q|² drifts out of tolerance, so frame f is exactly what f steps give.

#include "brougham/math/transform.hpp"
#include "brougham/scene/scene.hpp"

namespace brougham {

// Tolerance on |q|² − 1 for the spin's renormalization.
inline constexpr float spin_renormalize_tolerance = 1e-5f;

// Frames the scene has: [animation] frames, or 1 for a still scene.
int frame_count(const Scene& scene);

// The object's transform at `frame` (its static transform when it is not animated).
Transform transform_at_frame(const SceneObject& object, const Scene& scene, int frame);

// A copy of the scene with every object posed at `frame`.
Scene scene_at_frame(const Scene& scene, int frame);

} // namespace brougham
