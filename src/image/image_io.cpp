// Which writer handles which extension (the table is in image_io.hpp).
#include "brougham/image/image_io.hpp"

#include <algorithm>
#include <cctype>

#include "brougham/core/atomic_file.hpp"
#include "brougham/core/diagnostics.hpp"
#include "image/image_file_formats.hpp"

namespace brougham {

ImageFormat image_format_of(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".png") return ImageFormat::png;
    if (ext == ".exr") return ImageFormat::exr;
    if (ext == ".tif" || ext == ".tiff" || ext == ".hdr") return ImageFormat::oiio_float;
    if (ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tga" || ext == ".ppm")
        return ImageFormat::oiio_srgb8;
    return ImageFormat::unknown;
}

WriteSummary write_image(const Image& image, const std::filesystem::path& path) {
    switch (image_format_of(path)) {
    case ImageFormat::png:
        if (image.color.size() != image.pixel_count())
            throw Error(FileLoc{path.string()},
                        "image buffers do not match its size (internal error)");
        return write_png_rgb8(image.color, image.width, image.height, path, image.encoding,
                              image.exposure, image.metadata);
    case ImageFormat::exr:
        return formats::write_exr(image, path);
    case ImageFormat::oiio_float:
        return formats::write_oiio_rgb(image, path, formats::RgbStorage::linear_float);
    case ImageFormat::oiio_srgb8:
        return formats::write_oiio_rgb(image, path, formats::RgbStorage::srgb_uint8);
    case ImageFormat::unknown:
        break;
    }
    const std::string ext = path.extension().string();
    throw Error(FileLoc{path.string()},
                (ext.empty() ? std::string("no extension") : "unknown extension '" + ext + "'") +
                    ": brougham writes .png, .exr, .tif, .tiff, .hdr, .jpg, .jpeg, .bmp, .tga, "
                    ".ppm");
}

std::string metadata_value(const ImageMetadata& metadata, const std::string& name) {
    for (const auto& [key, value] : metadata)
        if (key == name) return value;
    return {};
}

int FloatImage::find_channel(const std::string& name) const {
    const auto it = std::find(channels.begin(), channels.end(), name);
    return it == channels.end() ? -1 : int(it - channels.begin());
}

void write_float_image(const FloatImage& image, const std::filesystem::path& path) {
    if (image_format_of(path) != ImageFormat::png) {
        formats::write_oiio_float_image(image, path);
        return;
    }
    const std::size_t nch = image.channel_count();
    if (image.width <= 0 || image.height <= 0 || nch < 1 || nch > 4 ||
        image.values.size() != image.pixel_count() * nch)
        throw Error(FileLoc{path.string()},
                    "a PNG holds 1 to 4 channels of a non-empty image (internal error)");
    std::vector<std::uint8_t> bytes(image.values.size());
    std::transform(image.values.begin(), image.values.end(), bytes.begin(), quantize_unorm8);
    std::vector<std::byte> png;
    try {
        png = formats::encode_png(bytes.data(), image.width, image.height, int(nch));
    } catch (const Error& e) {
        throw Error(FileLoc{path.string()}, e.message());
    }
    write_file_atomically(path, png);
}

} // namespace brougham
