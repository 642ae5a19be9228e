// PNG output: encoded into memory (png_encoder.cpp, png_text.cpp), then written atomically; and
// the metadata of a file read back (PNG here, other formats through the OpenImageIO plugin).
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "brougham/core/atomic_file.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/image/image_io.hpp"
#include "image/image_file_formats.hpp"

namespace brougham {

namespace {

void check_size(std::size_t have, int width, int height, std::size_t per_pixel,
                const std::filesystem::path& path) {
    if (width <= 0 || height <= 0)
        throw Error(FileLoc{path.string()}, "cannot write an empty image (" +
                                                std::to_string(width) + "x" +
                                                std::to_string(height) + ")");
    if (have != std::size_t(width) * std::size_t(height) * per_pixel)
        throw Error(FileLoc{path.string()}, "pixel buffer does not match " + std::to_string(width) +
                                                "x" + std::to_string(height) + " (internal error)");
}

void write_png_bytes(const std::uint8_t* pixels, int width, int height, int channels,
                     const std::filesystem::path& path, const ImageMetadata& metadata) {
    std::vector<std::byte> png;
    try {
        png = formats::encode_png(pixels, width, height, channels, metadata);
    } catch (const Error& e) {
        throw Error(FileLoc{path.string()}, e.message());
    }
    write_file_atomically(path, png);
}

} // namespace

void write_png_gray8(std::span<const std::uint8_t> values, int width, int height,
                     const std::filesystem::path& path, const ImageMetadata& metadata) {
    check_size(values.size(), width, height, 1, path);
    write_png_bytes(values.data(), width, height, 1, path, metadata);
}

void write_png_rgb8(std::span<const std::uint8_t> rgb, int width, int height,
                    const std::filesystem::path& path, const ImageMetadata& metadata) {
    check_size(rgb.size(), width, height, 3, path);
    write_png_bytes(rgb.data(), width, height, 3, path, metadata);
}

WriteSummary write_png_rgb8(std::span<const glm::vec3> pixels, int width, int height,
                            const std::filesystem::path& path, PixelEncoding encoding,
                            float exposure_stops, const ImageMetadata& metadata) {
    check_size(pixels.size(), width, height, 1, path);
    std::vector<std::uint8_t> rgb(pixels.size() * 3);
    WriteSummary summary;
    summary.nan_components = encode_pixels(pixels, exposure_stops, encoding, rgb);
    write_png_bytes(rgb.data(), width, height, 3, path, metadata);
    return summary;
}

ImageMetadata read_image_metadata(const std::filesystem::path& path) {
    if (image_format_of(path) != ImageFormat::png) return formats::read_oiio_metadata(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(FileLoc{path.string()}, "cannot read the file");
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    return formats::png_text_chunks(std::as_bytes(std::span(bytes.data(), bytes.size())));
}

} // namespace brougham
