#pragma once
// Resolve: the framebuffer's samples → one value per pixel, ready to be written.
//
//   colour   mean of the samples, in linear light (a box filter: MSAA's standard resolve);
//   coverage the fraction of samples some triangle drew (depth < 1);
//   depth    planar depth −z_camera of the nearest sample, +inf where nothing was drawn.

#include "brougham/camera.hpp"
#include "brougham/framebuffer.hpp"
#include "brougham/image.hpp"

namespace brougham {

Image resolve_framebuffer(const Framebuffer& fb, const Camera& camera);

// Planar depth (−z in camera space) of window depth z_w ∈ [0, 1) for this camera's projection.
double planar_depth(const Camera& camera, float window_z);

} // namespace brougham
