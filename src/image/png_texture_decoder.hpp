#pragma once
// PNG textures decoded in brougham_core with stb_image, so that a scene whose textures are all
// PNG never loads the OpenImageIO plugin (oiio_plugin.hpp), whose dependency tree costs more to
// load than a small render takes.
//
// The pixels are the ones the plugin gives for the same file, value for value: 8-bit files as
// 8-bit codes, 16-bit files as floats v / 65535; palettes and tRNS expanded to RGB(A), gray
// below 8 bits scaled to 8; and alpha associated as OpenImageIO's PNG reader does without a
// gAMA chunk (c = c·a / max, truncated, in the file's integer type). A PNG with alpha and a
// gAMA chunk is left to the plugin, which associates alpha in that gamma's linear space; so is
// a PNG whose first IDAT chunk is empty, which stb_image 2.27 mishandles (png_texture_decoder.cpp).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "image/oiio_plugin.hpp"

namespace brougham {

// The pixels of `bytes`, the content of the texture file `path`, when it is a PNG this decoder
// takes (see above); nullopt for any other file, which the plugin reads. The decoded pixels
// may take at most `max_bytes` (texture_memory_bytes, checked from IHDR before decoding).
// Throws Error("<path>: cannot read texture: …") when the PNG is damaged.
std::optional<oiio_plugin::TexturePixels> decode_png_texture(const std::string& bytes,
                                                             const std::filesystem::path& path,
                                                             std::uint64_t max_bytes);

} // namespace brougham
