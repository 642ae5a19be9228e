// stb_image's header parsing, compiled here with every function static to this file, so that
// another translation unit may compile its own copy of stb_image without a clash.
#include "brougham/image/image_header.hpp"

#include <climits>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#define STBI_NO_FAILURE_STRINGS
#define STBI_NO_LINEAR
#include <stb_image.h>

namespace brougham {

std::optional<ImageHeader> probe_image_header(std::string_view bytes) {
    if (bytes.empty() || bytes.size() > std::size_t(INT_MAX)) return std::nullopt;
    ImageHeader header;
    if (!stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()),
                               &header.width, &header.height, &header.channels))
        return std::nullopt;
    if (header.width < 1 || header.height < 1 || header.channels < 1) return std::nullopt;
    return header;
}

} // namespace brougham
