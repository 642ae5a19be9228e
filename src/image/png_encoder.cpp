// PNG encoding: stb_image_write compiled into brougham (its functions static to this file)
// with zlib's deflate at level 6 (libpng's default) in place of stb's own, slower deflate
// (bench/RESULTS.md, "Figures moved out of the code"). The PNG is deterministic: same zlib, same
// level, same bytes.

#include <cstdlib>
#include <vector>

#include <zlib.h>

#include "brougham/core/diagnostics.hpp"
#include "image/image_file_formats.hpp"

namespace {

// STBIW_ZLIB_COMPRESS's contract: a zlib stream of `data` in a buffer from STBIW_MALLOC
// (malloc), its size in *out_len; null on failure. stb's `quality` (its level) is ignored.
unsigned char* zlib_deflate(const unsigned char* data, int data_len, int* out_len, int) {
    uLongf size = compressBound(uLong(data_len));
    auto* out = static_cast<unsigned char*>(std::malloc(size));
    if (!out) return nullptr;
    if (compress2(out, &size, data, uLong(data_len), 6) != Z_OK) {
        std::free(out);
        return nullptr;
    }
    *out_len = int(size);
    return out;
}

} // namespace

#define STBIW_ZLIB_COMPRESS zlib_deflate
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace brougham::formats {

namespace {

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::byte>*>(context);
    const auto* first = static_cast<const std::byte*>(data);
    out->insert(out->end(), first, first + size);
}

} // namespace

std::vector<std::byte> encode_png(const std::uint8_t* pixels, int width, int height, int channels,
                                  const ImageMetadata& metadata) {
    std::vector<std::byte> png;
    if (stbi_write_png_to_func(append_bytes, &png, width, height, channels, pixels,
                               width * channels) == 0)
        throw Error("stb_image_write could not encode the PNG");
    insert_text_chunks(png, metadata); // stb_image_write writes no text chunks (png_text.cpp)
    return png;
}

} // namespace brougham::formats
