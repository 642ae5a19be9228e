#pragma once
// A resolved image, ready to be written: one value per pixel, row 0 at the top.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "brougham/image/srgb.hpp"

namespace brougham {

// Largest image side brougham draws, in pixels: a scene's width and height, --width and
// --height, and every framebuffer. It bounds the framebuffer's memory and keeps the
// rasterizer's 64-bit edge functions exact (raster/fixed_point.hpp gives the range proof).
inline constexpr int max_image_side = 16384;

// An extra named channel set written to EXR (`--aov normal` → normal.X, normal.Y, normal.Z).
struct Aov {
    std::string name;                  // e.g. "normal", "object_id"
    std::vector<std::string> channels; // e.g. {"X", "Y", "Z"} or {"id"}
    std::vector<float> values;         // pixel-major: values[pixel * channels.size() + c]
};

// Text attributes carried by an output file, in order: name → value. PNG holds each as a text
// chunk (tEXt, or iTXt for a value that is not ASCII) right after IHDR, EXR as a string
// attribute (image_io.hpp). Pixels never depend on them: a comparison decodes pixels only.
using ImageMetadata = std::vector<std::pair<std::string, std::string>>;

struct Image {
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> color; // linear RGB, background included
    std::vector<float> coverage;  // 1 where geometry was drawn, else 0 (fraction under MSAA)
    std::vector<float> depth;     // planar depth (−z in camera space), +inf where nothing drawn
    std::vector<Aov> aovs;

    // Written as EXR attributes (Imath is row-vector: GLM's column-major memory as is).
    glm::mat4 world_to_camera{1.0f};
    glm::mat4 world_to_ndc{1.0f};
    std::string scene_path;
    float exposure = 0; // stops, applied before the sRGB encode of 8-bit outputs
    // How 8-bit formats turn colour into codes: the image is sRGB-encoded after exposure; a
    // data view (depth, normals, …) is raw, round(255·v), and carries exposure 0.
    PixelEncoding encoding = PixelEncoding::srgb;
    ImageMetadata metadata; // written into the file (see ImageMetadata)

    std::size_t pixel_count() const { return std::size_t(width) * std::size_t(height); }
};

// An image already encoded for an 8-bit file: interleaved RGB bytes, row 0 at the top. For the
// shaded view these are the image's colour × 2^exposure through the sRGB table (srgb.hpp),
// the bytes its PNG holds, made without the float Image in between.
struct Rgb8Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> bytes; // 3 per pixel
    std::size_t nan_components = 0;  // NaN colour components, written as 0
    ImageMetadata metadata;          // written into the file, as Image's
};

} // namespace brougham
