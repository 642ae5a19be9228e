// stb_image's header parsing, compiled here with every function static to this file, so that
// another translation unit may compile its own copy of stb_image without a clash.
#include "brougham/image/image_header.hpp"

#include <climits>
#include <cstdint>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#define STBI_NO_FAILURE_STRINGS
#define STBI_NO_LINEAR
#include <stb_image.h>

#include "image/big_endian.hpp"

namespace brougham {

namespace {

// PNG's IHDR, read here because stb_image refuses the header of a PNG whose pixels exceed
// 2^30 bytes, which are exactly the ones the budget must see. A palette counts 4 channels (it
// may decode with alpha).
std::optional<ImageHeader> png_header(std::string_view bytes) {
    if (bytes.size() < 26 || !bytes.starts_with("\x89PNG\r\n\x1a\n") ||
        bytes.substr(12, 4) != "IHDR")
        return std::nullopt;
    const std::uint32_t width = big_endian32(bytes, 16), height = big_endian32(bytes, 20);
    if (width < 1 || height < 1 || width > INT_MAX || height > INT_MAX) return std::nullopt;
    const unsigned colour = static_cast<unsigned char>(bytes[25]);
    const int channels = colour == 0 ? 1 : colour == 4 ? 2 : colour == 2 ? 3 : 4;
    return ImageHeader{int(width), int(height), channels};
}

} // namespace

std::optional<ImageHeader> probe_image_header(std::string_view bytes) {
    if (bytes.empty() || bytes.size() > std::size_t(INT_MAX)) return std::nullopt;
    if (const auto png = png_header(bytes)) return png;
    ImageHeader header;
    if (!stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()),
                               &header.width, &header.height, &header.channels))
        return std::nullopt;
    if (header.width < 1 || header.height < 1 || header.channels < 1) return std::nullopt;
    return header;
}

} // namespace brougham
