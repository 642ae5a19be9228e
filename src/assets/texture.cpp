#include "brougham/assets/texture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <system_error>

#include "brougham/core/allocation_budget.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/core/file_ledger.hpp"
#include "brougham/image/image_header.hpp"
#include "brougham/image/srgb.hpp"
#include "image/oiio_plugin.hpp"

namespace brougham {
namespace {

// The next level down: each side halved (never below 1), each texel the mean of its 2×2
// parents (the last row/column repeated when a side is odd).
MipLevel downsample(const MipLevel& in) {
    MipLevel out;
    out.width = std::max(1, in.width / 2);
    out.height = std::max(1, in.height / 2);
    out.texels.resize(std::size_t(out.width) * std::size_t(out.height));
    for (int y = 0; y < out.height; ++y) {
        const int y0 = std::min(2 * y, in.height - 1), y1 = std::min(2 * y + 1, in.height - 1);
        for (int x = 0; x < out.width; ++x) {
            const int x0 = std::min(2 * x, in.width - 1), x1 = std::min(2 * x + 1, in.width - 1);
            const glm::vec4 sum = (in.at(x0, y0) + in.at(x1, y0)) + (in.at(x0, y1) + in.at(x1, y1));
            out.texels[std::size_t(y) * std::size_t(out.width) + std::size_t(x)] = sum * 0.25f;
        }
    }
    return out;
}

int wrap_index(int i, int size, WrapMode wrap) {
    if (wrap == WrapMode::clamp) return std::clamp(i, 0, size - 1);
    const int r = i % size;
    return r < 0 ? r + size : r;
}

// uv → continuous texel coordinates of a level (texel centres at integers + 0.5), wrapped for
// repeat so that huge coordinates keep their precision.
glm::vec2 texel_space(glm::vec2 uv, const MipLevel& level, WrapMode wrap) {
    float u = uv.x, t = 1.0f - uv.y; // t runs down the image
    if (wrap == WrapMode::repeat) {
        u = u - std::floor(u);
        t = t - std::floor(t);
    }
    return {u * float(level.width), t * float(level.height)};
}

glm::vec4 lerp(const glm::vec4& a, const glm::vec4& b, float f) {
    return a + (b - a) * f;
}

} // namespace

Texture::Texture(int width, int height, std::vector<glm::vec4> texels) {
    if (width < 1 || height < 1 || texels.size() != std::size_t(width) * std::size_t(height))
        throw std::invalid_argument("Texture: size does not match the texels");
    levels_.push_back({width, height, std::move(texels)});
    while (levels_.back().width > 1 || levels_.back().height > 1)
        levels_.push_back(downsample(levels_.back()));
}

Texture Texture::missing_checker() {
    constexpr int size = 64, cell = 8;
    std::vector<glm::vec4> texels(size * size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            texels[std::size_t(y * size + x)] =
                ((x / cell + y / cell) % 2 == 0) ? glm::vec4(1, 0, 1, 1) : glm::vec4(0, 0, 0, 1);
    return Texture(size, size, std::move(texels));
}

glm::vec4 Texture::texel(int level_index, int x, int y, WrapMode wrap) const {
    const MipLevel& l = level(level_index);
    return l.at(wrap_index(x, l.width, wrap), wrap_index(y, l.height, wrap));
}

glm::vec4 Texture::sample_nearest(glm::vec2 uv, WrapMode wrap, int level_index) const {
    const glm::vec2 p = texel_space(uv, level(level_index), wrap);
    return texel(level_index, int(std::floor(p.x)), int(std::floor(p.y)), wrap);
}

glm::vec4 Texture::sample_bilinear(glm::vec2 uv, WrapMode wrap, int level_index) const {
    const glm::vec2 p = texel_space(uv, level(level_index), wrap) - glm::vec2(0.5f);
    const float fx = std::floor(p.x), fy = std::floor(p.y);
    const int x = int(fx), y = int(fy);
    const float ax = p.x - fx, ay = p.y - fy;
    const glm::vec4 top =
        lerp(texel(level_index, x, y, wrap), texel(level_index, x + 1, y, wrap), ax);
    const glm::vec4 bottom =
        lerp(texel(level_index, x, y + 1, wrap), texel(level_index, x + 1, y + 1, wrap), ax);
    return lerp(top, bottom, ay);
}

float Texture::level_of_detail(glm::vec2 duv_dx, glm::vec2 duv_dy) const {
    const float w = float(width()), h = float(height());
    const float dx = std::sqrt((duv_dx.x * w) * (duv_dx.x * w) + (duv_dx.y * h) * (duv_dx.y * h));
    const float dy = std::sqrt((duv_dy.x * w) * (duv_dy.x * w) + (duv_dy.y * h) * (duv_dy.y * h));
    const float rho = std::max(dx, dy);
    if (!(rho > 1.0f)) return 0.0f; // magnified, or a NaN derivative
    return std::min(std::log2(rho), float(level_count() - 1));
}

glm::vec4 Texture::sample_trilinear(glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy,
                                    WrapMode wrap) const {
    const float lod = level_of_detail(duv_dx, duv_dy);
    const int base = int(std::floor(lod));
    const float f = lod - float(base);
    const glm::vec4 near = sample_bilinear(uv, wrap, base);
    if (f == 0.0f || base + 1 >= level_count()) return near;
    return lerp(near, sample_bilinear(uv, wrap, base + 1), f);
}

std::size_t Texture::bytes() const {
    std::size_t total = 0;
    for (const MipLevel& l : levels_) total += l.texels.size() * sizeof(glm::vec4);
    return total;
}

std::uint64_t texture_bytes(int width, int height, int channels) {
    return oiio_plugin::texture_memory_bytes(width, height, channels);
}

Texture load_texture(const std::filesystem::path& path, ColorSpace space) {
    return load_texture(path, space, Diagnostics{});
}

Texture load_texture(const std::filesystem::path& path, ColorSpace space,
                     const Diagnostics& guards) {
    const FileLoc where{path.string()};
    const RegularFile bytes = read_input(path, "texture", "a texture the scene uses", guards);
    AllocationBudget* budget = guards.budget();
    // The header first: its size (and the file's bytes, held while decoding) is charged to the
    // budget before anything is decoded; a format without a header here (EXR, TIFF) is checked
    // by the decoder against what is left, and charged after.
    const std::optional<ImageHeader> header = probe_image_header(bytes.bytes);
    auto charge = [&](int w, int h, int channels) {
        const std::uint64_t needed = texture_bytes(w, h, channels) + bytes.bytes.size();
        budget->reserve(needed, where,
                        "the texture (" + std::to_string(w) + "x" + std::to_string(h) + ")");
        return needed;
    };
    std::uint64_t allowed = no_size_limit;
    if (budget)
        allowed =
            (header ? charge(header->width, header->height, header->channels) : 0) + budget->left();
    const oiio_plugin::TexturePixels file =
        oiio_plugin::functions().read_texture_pixels(bytes.bytes, path, allowed);
    if (budget && !header) charge(file.width, file.height, file.channels);
    const int width = file.width, height = file.height, channels = file.channels;
    const bool is_8bit = file.is_8bit, is_float = file.is_float;
    const std::vector<std::uint8_t>& codes = file.codes;
    const std::vector<float>& values = file.values;
    const bool decode = space == ColorSpace::srgb && !is_float;

    // Convert: one value per channel, RGB through the sRGB decode for colour textures.
    auto value = [&](std::size_t i, bool colour) -> float {
        if (is_8bit) return colour && decode ? decode_srgb(codes[i]) : float(codes[i]) / 255.0f;
        if (colour && decode)
            return float(linear_from_srgb_exact(std::clamp(values[i], 0.0f, 1.0f)));
        return values[i];
    };
    std::vector<glm::vec4> texels(std::size_t(width) * std::size_t(height));
    for (std::size_t p = 0; p < texels.size(); ++p) {
        const std::size_t i = p * std::size_t(channels);
        glm::vec4 t{0, 0, 0, 1};
        if (channels <= 2) {
            const float g = value(i, true);
            t = {g, g, g, channels == 2 ? value(i + 1, false) : 1.0f};
        } else {
            t = {value(i, true), value(i + 1, true), value(i + 2, true),
                 channels >= 4 ? value(i + 3, false) : 1.0f};
        }
        if (space == ColorSpace::mask && (channels == 1 || channels == 3)) t.a = t.r;
        texels[p] = t;
    }
    return Texture(width, height, std::move(texels));
}

} // namespace brougham
