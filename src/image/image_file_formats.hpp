#pragma once
// Private to brougham_core: the per-format writers behind image_io.hpp's dispatch. Each one
// writes through AtomicFile and throws Error("<path>: <reason>").

#include <filesystem>
#include <span>

#include "brougham/image/image_io.hpp"

namespace brougham::formats {

// PNG bytes (stb_image_write) of 8-bit interleaved pixels with 1–4 channels, with a text chunk
// per metadata entry right after IHDR (tEXt for Latin-1-safe ASCII, iTXt otherwise).
std::vector<std::byte> encode_png(const std::uint8_t* pixels, int width, int height, int channels,
                                  const ImageMetadata& metadata = {});

// Inserts one text chunk per metadata entry after the IHDR chunk of PNG bytes (png_text.cpp).
void insert_text_chunks(std::vector<std::byte>& png, const ImageMetadata& metadata);

// The text chunks (tEXt and uncompressed iTXt) of PNG file bytes, in file order; empty for bytes
// that are not a PNG.
ImageMetadata png_text_chunks(std::span<const std::byte> png);

// OpenEXR with colour, coverage, depth, AOVs and attributes (image_io.hpp).
WriteSummary write_exr(const Image& image, const std::filesystem::path& path);

// Three-channel RGB through OpenImageIO: linear float, or 8-bit sRGB after exposure.
enum class RgbStorage { linear_float, srgb_uint8 };
WriteSummary write_oiio_rgb(const Image& image, const std::filesystem::path& path,
                            RgbStorage storage);

// The string attributes of an image file OpenImageIO reads (an EXR's), in the file's order.
ImageMetadata read_oiio_metadata(const std::filesystem::path& path);

// A FloatImage as it is, through OpenImageIO (float if the format can hold it, else 8-bit).
void write_oiio_float_image(const FloatImage& image, const std::filesystem::path& path);

} // namespace brougham::formats
