// Everything brougham reads or writes through OpenImageIO: EXR (with its channels and
// attributes), the other OIIO formats, and reading any image for `compare`. The only writer
// .cpp that includes OIIO, to keep its heavy headers out of the rest of the build.
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <OpenImageIO/imageio.h>

#include "brougham/core/atomic_file.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/core/version.hpp"
#include "brougham/image/image_io.hpp"
#include "image/image_file_formats.hpp"
#include "image/oiio_plugin.hpp"
#include "oiio_plugin/oiio_memory_input.hpp"

namespace brougham {

namespace {

// A limit on what read_image allocates, so a corrupt header cannot ask for terabytes: 2^28
// floats (1 GiB, e.g. 8192² RGBA) is far beyond any golden image.
constexpr std::size_t max_read_values = std::size_t(1) << 28;

// Opens `temp` with the writer OIIO picks for `target`'s extension and writes `pixels`.
void write_with_oiio(const std::filesystem::path& target, const std::filesystem::path& temp,
                     const OIIO::ImageSpec& spec, OIIO::TypeDesc pixel_type, const void* pixels) {
    const FileLoc where{target.string()};
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(target.string());
    if (!out) throw Error(where, "no OpenImageIO writer for this extension: " + OIIO::geterror());
    if (!out->open(temp.string(), spec))
        throw Error(where, "OpenImageIO cannot open the file: " + out->geterror());
    const bool written = out->write_image(pixel_type, pixels);
    const bool closed = out->close();
    if (!written || !closed) throw Error(where, "OpenImageIO write failed: " + out->geterror());
}

void check_image(const Image& image, const std::filesystem::path& path) {
    const FileLoc where{path.string()};
    const std::size_t n = image.pixel_count();
    if (image.width <= 0 || image.height <= 0) throw Error(where, "cannot write an empty image");
    if (image.color.size() != n || (!image.coverage.empty() && image.coverage.size() != n) ||
        (!image.depth.empty() && image.depth.size() != n))
        throw Error(where, "image buffers do not match its size (internal error)");
    for (const Aov& aov : image.aovs)
        if (aov.channels.empty() || aov.values.size() != n * aov.channels.size())
            throw Error(where, "AOV '" + aov.name + "' does not match the image (internal error)");
}

// The image's metadata as string attributes (a later one of the same name replaces Software's).
void add_metadata(OIIO::ImageSpec& spec, const ImageMetadata& metadata) {
    for (const auto& [name, value] : metadata) spec.attribute(name, value);
}

float finite_or_zero(float v, std::size_t& nan_count) {
    if (std::isnan(v)) {
        ++nan_count;
        return 0.0f;
    }
    return v;
}

} // namespace

namespace formats {

WriteSummary write_exr(const Image& image, const std::filesystem::path& path) {
    check_image(image, path);
    const std::size_t n = image.pixel_count();

    // Channel layout: R G B [A] [Z] then each AOV's channels, all interleaved as float; OIIO
    // converts to each channel's own format (half colour, float depth and AOVs).
    std::vector<std::string> names{"R", "G", "B"};
    std::vector<OIIO::TypeDesc> formats(3, OIIO::TypeDesc::HALF);
    int alpha_channel = -1, z_channel = -1;
    if (!image.coverage.empty()) {
        alpha_channel = int(names.size());
        names.push_back("A");
        formats.push_back(OIIO::TypeDesc::HALF);
    }
    if (!image.depth.empty()) {
        z_channel = int(names.size());
        names.push_back("Z");
        formats.push_back(OIIO::TypeDesc::FLOAT); // depth needs float: half has 11 bits
    }
    for (const Aov& aov : image.aovs)
        for (const std::string& c : aov.channels) {
            names.push_back(aov.name + "." + c);
            formats.push_back(OIIO::TypeDesc::FLOAT);
        }

    const std::size_t nch = names.size();
    std::vector<float> pixels(n * nch);
    WriteSummary summary;
    for (std::size_t i = 0; i < n; ++i) {
        float* p = &pixels[i * nch];
        for (int c = 0; c < 3; ++c)
            p[c] = finite_or_zero(image.color[i][c], summary.nan_components);
        std::size_t k = 3;
        if (alpha_channel >= 0) p[k++] = image.coverage[i];
        if (z_channel >= 0) p[k++] = image.depth[i];
        for (const Aov& aov : image.aovs)
            for (std::size_t c = 0; c < aov.channels.size(); ++c)
                p[k++] = aov.values[i * aov.channels.size() + c];
    }

    OIIO::ImageSpec spec(image.width, image.height, int(nch), OIIO::TypeDesc::HALF);
    spec.channelnames = names;
    spec.channelformats = formats;
    spec.alpha_channel = alpha_channel;
    spec.z_channel = z_channel;
    spec.attribute("compression", "zip");
    spec.attribute("oiio:ColorSpace", "Linear");
    // Imath's M44f is row-vector (p' = p·M) and row-major; GLM is column-vector and
    // column-major. The same 16 floats are therefore the same transform in both: no transpose.
    spec.attribute("worldToCamera", OIIO::TypeMatrix44, &image.world_to_camera[0][0]);
    spec.attribute("worldToNDC", OIIO::TypeMatrix44, &image.world_to_ndc[0][0]);
    spec.attribute("Software", std::string("brougham ") + version);
    if (!image.scene_path.empty()) spec.attribute("brougham:scene", image.scene_path);
    add_metadata(spec, image.metadata);

    write_file_atomically(path, [&](const std::filesystem::path& temp) {
        write_with_oiio(path, temp, spec, OIIO::TypeDesc::FLOAT, pixels.data());
    });
    return summary;
}

WriteSummary write_oiio_rgb(const Image& image, const std::filesystem::path& path,
                            RgbStorage storage) {
    check_image(image, path);
    const std::size_t n = image.pixel_count();
    WriteSummary summary;
    if (storage == RgbStorage::srgb_uint8) {
        std::vector<std::uint8_t> rgb(n * 3);
        summary.nan_components = encode_pixels(image.color, image.exposure, image.encoding, rgb);
        OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
        if (image.encoding == PixelEncoding::srgb) spec.attribute("oiio:ColorSpace", "sRGB");
        spec.attribute("Software", std::string("brougham ") + version);
        add_metadata(spec, image.metadata);
        write_file_atomically(path, [&](const std::filesystem::path& temp) {
            write_with_oiio(path, temp, spec, OIIO::TypeDesc::UINT8, rgb.data());
        });
        return summary;
    }
    std::vector<float> rgb(n * 3);
    for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c)
            rgb[i * 3 + std::size_t(c)] = finite_or_zero(image.color[i][c], summary.nan_components);
    OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
    spec.attribute("oiio:ColorSpace", "Linear");
    spec.attribute("Software", std::string("brougham ") + version);
    add_metadata(spec, image.metadata);
    write_file_atomically(path, [&](const std::filesystem::path& temp) {
        write_with_oiio(path, temp, spec, OIIO::TypeDesc::FLOAT, rgb.data());
    });
    return summary;
}

void write_oiio_float_image(const FloatImage& image, const std::filesystem::path& path) {
    const FileLoc where{path.string()};
    if (image.width <= 0 || image.height <= 0 || image.channels.empty() ||
        image.values.size() != image.pixel_count() * image.channel_count())
        throw Error(where, "image buffers do not match its size (internal error)");
    std::unique_ptr<OIIO::ImageOutput> probe = OIIO::ImageOutput::create(path.string());
    if (!probe) throw Error(where, "unknown image format '" + path.extension().string() + "'");
    // Formats that cannot hold floats (JPEG, BMP, …) get 8-bit values; OIIO scales by 255.
    const std::string format = probe->format_name();
    const bool holds_float = format == "openexr" || format == "hdr" || format == "tiff";
    OIIO::ImageSpec spec(image.width, image.height, int(image.channel_count()),
                         holds_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    spec.channelnames = image.channels;
    write_file_atomically(path, [&](const std::filesystem::path& temp) {
        write_with_oiio(path, temp, spec, OIIO::TypeDesc::FLOAT, image.values.data());
    });
}

ImageMetadata read_oiio_metadata(const std::filesystem::path& path) {
    const FileLoc where{path.string()};
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path.string());
    if (!in) throw Error(where, "cannot read: " + OIIO::geterror());
    ImageMetadata metadata;
    for (const OIIO::ParamValue& p : in->spec().extra_attribs)
        if (p.type() == OIIO::TypeDesc::STRING)
            metadata.emplace_back(p.name().string(), p.get_string());
    in->close();
    return metadata;
}

} // namespace formats

namespace oiio_plugin {

FloatImage read_image_bytes(const std::string& bytes, const std::filesystem::path& path,
                            std::uint64_t max_bytes) {
    const FileLoc where{path.string()};
    OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
    StderrCapture library_lines;
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path.string(), nullptr, &memory);
    if (!in) {
        std::string reason = with_library_lines(OIIO::geterror(), library_lines.text());
        if (reason.empty()) reason = "not an image OpenImageIO can read";
        throw Error(where, "cannot read: " + reason);
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.deep) throw Error(where, "deep images are not supported");
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw Error(where, "the image has no pixels");
    FloatImage image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.channelnames;
    image.channels.resize(std::size_t(spec.nchannels));
    if (image.pixel_count() > max_read_values / image.channel_count())
        throw Error(where, "image too large to compare (" + std::to_string(spec.width) + "x" +
                               std::to_string(spec.height) + ")");
    const std::uint64_t needed = image.pixel_count() * image.channel_count() * sizeof(float);
    if (needed > max_bytes)
        throw Error(where, "cannot read: its " + std::to_string(spec.width) + "x" +
                               std::to_string(spec.height) + " pixels need " +
                               std::to_string(needed) + " bytes, more than the " +
                               std::to_string(max_bytes) + " left of the memory budget");
    image.values.resize(image.pixel_count() * image.channel_count());
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.values.data())) {
        std::string reason = with_library_lines(in->geterror(), library_lines.text());
        if (reason.empty()) reason = "read failed";
        throw Error(where, "cannot read: " + reason);
    }
    in->close();
    return image;
}

} // namespace oiio_plugin

} // namespace brougham
