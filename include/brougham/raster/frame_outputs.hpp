#pragma once
// What a frame is resolved into: only what its caller asks for. The tiled rasterizer resolves
// each tile from its tile-local samples straight into these (raster/tiled_rasterizer.hpp); the
// reference rasterizer resolves its whole framebuffer into them at the frame's end
// (raster/reference_rasterizer.hpp). Both go through the per-pixel functions of
// raster/resolve.hpp, so they write the same bits.
//
//   framebuffer  every sample as drawn: colour, depth, object id, and each pixel's overdraw
//                count (API users, and views that need frame-wide values);
//   image        the resolve of raster/resolve.hpp: mean colour in linear light, coverage,
//                planar depth (from `camera`), and the camera's two matrices (EXR, and views
//                drawn over the resolved image);
//   rgb8         the resolved colour × 2^exposure, sRGB-encoded (image/srgb.hpp): the bytes a
//                PNG of the image holds, made without the float image in between;
//   depths       each pixel's depth of a 1-sample frame (a shadow map).
// Every output given must already have the frame's size (size_outputs below does that); a
// pixel no triangle touched resolves as the background: colour, coverage 0, depth +inf (1 in
// `depths` and the framebuffer), object id 0, overdraw 0.

#include <cstdint>
#include <vector>

#include "brougham/image/image.hpp"
#include "brougham/math/camera.hpp"
#include "brougham/raster/framebuffer.hpp"

namespace brougham::raster {

struct FrameOutputs {
    Framebuffer* framebuffer = nullptr;
    Image* image = nullptr;
    const Camera* camera = nullptr; // needed with `image`
    Rgb8Image* rgb8 = nullptr;
    float exposure = 0; // stops, for rgb8
    std::vector<float>* depths = nullptr;

    bool any() const { return framebuffer || image || rgb8 || depths; }
};

// The start of a frame: its size and what a pixel holds before any triangle reaches it.
struct FrameSpec {
    int width = 1, height = 1, samples = 1;
    glm::vec4 background{0, 0, 0, 1}; // every sample's colour (depth 1, object id 0)
};

// Gives every output the frame's size, reusing its buffers (a frame of the same size
// allocates nothing); the framebuffer must already have it (Framebuffer has a fixed size).
// Throws std::invalid_argument when it does not, when the frame's sides are not in
// [1, max_image_side] or its samples not 1 or 4, or when `depths` is asked of a frame with more
// than one sample.
void size_outputs(const FrameSpec& spec, const FrameOutputs& outputs);

} // namespace brougham::raster
