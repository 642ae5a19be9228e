#pragma once
// Image files in and out.
//
// Output format follows the extension (case-insensitive):
//   .png          RGB 8-bit, linear colour × 2^exposure, clamped, sRGB-encoded by table (or raw,
//                 round(255·v), for an image whose `encoding` is raw), with the image's
//                 metadata as text chunks after IHDR (stb_image_write, then png_text.cpp)
//   .exr          half R,G,B (linear, no exposure, no clamp), half A = coverage, float Z =
//                 planar depth (+inf where nothing was drawn), float AOV channels
//                 "<aov>.<channel>", and the attributes worldToCamera and worldToNDC
//                 (TypeMatrix44: GLM's column-major memory as is, which is what Imath's
//                 row-vector convention reads as the same transform), Software = "brougham
//                 <version>", brougham:scene = the scene path, and each metadata entry as a
//                 string attribute
//   .tif .tiff .hdr  linear float RGB through OpenImageIO
//   .jpg .jpeg .bmp .tga .ppm  8-bit RGB through OpenImageIO, encoded as for PNG
// Any other extension is an Error. In every format a NaN colour component is written as 0
// and counted. Every write is atomic (atomic_file.hpp): on failure the target is untouched
// and brougham::Error("<path>: <reason>") is thrown.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "brougham/core/diagnostics.hpp"
#include "brougham/image/image.hpp"
#include "brougham/image/srgb.hpp"

namespace brougham {

// What a write did that a user may want to know (reported by `render --stats`).
struct WriteSummary {
    std::size_t nan_components = 0; // NaN colour components written as 0
};

// The format an output path names by its extension, case-insensitively (the table above).
enum class ImageFormat {
    png,
    exr,
    oiio_float, // .tif .tiff .hdr
    oiio_srgb8, // .jpg .jpeg .bmp .tga .ppm
    unknown
};
ImageFormat image_format_of(const std::filesystem::path& path);

// Writes `image` in the format its extension names (see above). The image must be
// consistent: color has width·height entries; coverage and depth have width·height entries
// or are empty (then EXR omits A or Z); each AOV has width·height·channels values.
WriteSummary write_image(const Image& image, const std::filesystem::path& path);

// A one-channel 8-bit PNG of the values as they are (e.g. `--view overdraw` counts).
void write_png_gray8(std::span<const std::uint8_t> values, int width, int height,
                     const std::filesystem::path& path, const ImageMetadata& metadata = {});

// An RGB 8-bit PNG of float pixels: sRGB-encoded after exposure (images) or raw
// round(255·v) (debug views of data). Returns the NaN components written as 0.
WriteSummary write_png_rgb8(std::span<const glm::vec3> pixels, int width, int height,
                            const std::filesystem::path& path, PixelEncoding encoding,
                            float exposure_stops = 0, const ImageMetadata& metadata = {});

// An RGB 8-bit PNG of ready-made interleaved bytes (3 per pixel).
void write_png_rgb8(std::span<const std::uint8_t> rgb, int width, int height,
                    const std::filesystem::path& path, const ImageMetadata& metadata = {});

// The text metadata an image file carries: a PNG's tEXt and iTXt chunks (read without decoding
// the pixels or loading OpenImageIO), another format's string attributes (an EXR's). Empty when
// the file has none; Error("<path>: …") when it cannot be read.
ImageMetadata read_image_metadata(const std::filesystem::path& path);

// The value of `name` in `metadata`, or empty.
std::string metadata_value(const ImageMetadata& metadata, const std::string& name);

// Pixels as a file holds them, converted to float: integer files give code/max (8-bit:
// code/255; decoded from the file, *not* linearized), float files their values. Row 0 is the
// top.
struct FloatImage {
    int width = 0;
    int height = 0;
    std::vector<std::string> channels; // names as the file gives them, e.g. R, G, B, A, Z
    std::vector<float> values;         // interleaved: values[(y·width + x)·channels + c]

    std::size_t channel_count() const { return channels.size(); }
    std::size_t pixel_count() const { return std::size_t(width) * std::size_t(height); }
    float at(int x, int y, std::size_t c) const {
        return values[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * channels.size() + c];
    }
    // Index of the named channel, or -1.
    int find_channel(const std::string& name) const;
};

// The file of the OpenImageIO plugin this process uses (EXR, other formats, textures, compare),
// loading it when it is not yet. Where it is looked for: src/image/oiio_plugin.hpp —
// $BROUGHAM_PLUGIN_DIR alone when set, then beside an installed brougham executable, then the
// run path an installed brougham package gives the programs built against it. Throws Error
// naming every place tried when none has it.
std::filesystem::path image_plugin_path();

// Reads the first subimage of any file OpenImageIO can read. Throws Error("<path>: <reason>")
// when it cannot (missing, not a regular file, unreadable, corrupt, unknown format). The file
// is read as every input is (core/file_ledger.hpp, read_input): with `guards`, it is recorded
// in their ledger as "an input image" and its pixels must fit their memory budget.
FloatImage read_image(const std::filesystem::path& path);
FloatImage read_image(const std::filesystem::path& path, const Diagnostics& guards);

// Loads the OpenImageIO plugin now, as the first EXR write, texture or image read would (and
// throws that call's Error when it cannot), so a caller that times its work can keep the
// one-time load out of its figures.
void load_image_plugin();

// Writes a FloatImage as it is: .png → 8-bit raw round(255·v) (1, 2, 3 or 4 channels); any
// other extension OpenImageIO writes → float where the format allows, else 8-bit raw.
// Atomic like every write. Used for heatmaps and for tests that need files of exact values.
void write_float_image(const FloatImage& image, const std::filesystem::path& path);

} // namespace brougham
