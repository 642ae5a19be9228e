#pragma once
// An image file's size as its header declares it, read from the bytes before anything is
// decoded, so that a 69-byte PNG declaring 40000×40000 pixels is refused by the memory budget
// instead of allocating 19 GB (docs/robustness.md, "Limits").
//
// PNG's IHDR is read here; the other formats stb_image knows (JPEG, BMP, TGA, GIF, HDR, PSD,
// PIC, PNM) through its stbi_info_from_memory, which reads the header only. A format neither
// knows (EXR, TIFF), or a header stb_image refuses as too large, gives no header here; the
// decoder then checks the size it reads against the budget before it allocates
// (image/oiio_plugin.hpp, texture_memory_bytes).

#include <optional>
#include <string_view>

namespace brougham {

struct ImageHeader {
    int width = 0, height = 0, channels = 0;
};

std::optional<ImageHeader> probe_image_header(std::string_view bytes);

} // namespace brougham
