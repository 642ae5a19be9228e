#pragma once
// An image file's size as its header declares it, read from the bytes before anything is
// decoded, so that a 69-byte PNG declaring 40000×40000 pixels is refused by the memory budget
// instead of allocating 19 GB (docs/robustness.md, "Limits").
//
// The header is parsed by stb_image's stbi_info_from_memory (PNG, JPEG, BMP, TGA, GIF, HDR,
// PSD, PIC, PNM), which reads the header only. Formats it does not know (EXR, TIFF) give no
// header here; their decoder checks the size it reads against the budget itself
// (image/oiio_plugin.hpp).

#include <optional>
#include <string_view>

namespace brougham {

struct ImageHeader {
    int width = 0, height = 0, channels = 0;
};

std::optional<ImageHeader> probe_image_header(std::string_view bytes);

} // namespace brougham
