// Reading a texture file's pixels through OpenImageIO (PNG, JPEG, TGA, EXR, …). The
// conversion to linear texels and the mip chain are brougham_core's (assets/texture.cpp).

#include <string>

#include <OpenImageIO/imageio.h>

#include "brougham/core/diagnostics.hpp"
#include "image/oiio_plugin.hpp"
#include "oiio_plugin/oiio_memory_input.hpp"

namespace brougham::oiio_plugin {

TexturePixels read_texture_pixels(const std::string& bytes, const std::filesystem::path& path,
                                  std::uint64_t max_bytes) {
    const FileLoc where{path.string()};
    OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
    StderrCapture library_lines;
    auto input = OIIO::ImageInput::open(path.string(), nullptr, &memory);
    if (!input) {
        const std::string reason = with_library_lines(OIIO::geterror(), library_lines.text());
        throw Error(where, "cannot read texture: " + (reason.empty() ? "unknown format" : reason));
    }
    const OIIO::ImageSpec spec = input->spec();
    TexturePixels pixels;
    pixels.width = spec.width, pixels.height = spec.height, pixels.channels = spec.nchannels;
    if (pixels.width < 1 || pixels.height < 1 || pixels.channels < 1 || pixels.width > 65536 ||
        pixels.height > 65536 || pixels.channels > 64)
        throw Error(where, "cannot read texture: unsupported size");
    pixels.is_8bit = spec.format == OIIO::TypeDesc::UINT8;
    pixels.is_float = spec.format.is_floating_point();
    const std::size_t count =
        std::size_t(pixels.width) * std::size_t(pixels.height) * std::size_t(pixels.channels);
    check_texture_budget(where, pixels.width, pixels.height, pixels.channels, bytes.size(),
                         max_bytes);
    bool ok;
    if (pixels.is_8bit) {
        pixels.codes.resize(count);
        ok =
            input->read_image(0, 0, 0, pixels.channels, OIIO::TypeDesc::UINT8, pixels.codes.data());
    } else {
        pixels.values.resize(count);
        ok = input->read_image(0, 0, 0, pixels.channels, OIIO::TypeDesc::FLOAT,
                               pixels.values.data());
    }
    if (!ok) {
        const std::string reason = with_library_lines(input->geterror(), library_lines.text());
        throw Error(where, "cannot read texture: " + (reason.empty() ? "corrupt file" : reason));
    }
    return pixels;
}

} // namespace brougham::oiio_plugin
