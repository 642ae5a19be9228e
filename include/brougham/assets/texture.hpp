#pragma once
// A texture: linear RGBA float texels with a mip chain, sampled nearest, bilinear or trilinear.
//
// Conventions (tested in tests/texture_sampling_test.cpp):
// - Texture coordinates follow OBJ: u right, v **up**; image row 0 is the top, so v = 1 is the
//   top edge of the image. Texel (i, j) of an W×H level has its centre at
//   u = (i + 0.5) / W, v = 1 − (j + 0.5) / H.
// - Colour textures are sRGB-decoded to linear on load (colour_space srgb); data textures
//   (alpha maps) keep their values (linear). Alpha is never decoded.
// - Level 0 is the image; level k+1 halves each side (rounding down, never below 1) and each of
//   its texels is the mean of the 2×2 texels below it (clamped at an odd edge), in linear space.
// - The level of detail is λ = log2(ρ), ρ = max(|∂(u·W, v·H)/∂x|, |∂(u·W, v·H)/∂y|) of level 0
//   (the OpenGL formula, from the analytic screen-space derivatives), clamped to
//   [0, levels − 1]; trilinear blends the bilinear samples of ⌊λ⌋ and ⌊λ⌋ + 1 by the fraction.
// - Wrap modes (wrap_mode.hpp): repeat tiles the texture (u − ⌊u⌋, texel index mod size),
//   clamp holds the edge texels.
// Sampling reads only the texel arrays: no allocation, no virtual call, no global state. Every
// operation is in a fixed order (no FMA contraction in this project), so the same inputs give
// the same bits in both rasterizers.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "brougham/assets/wrap_mode.hpp"
#include "brougham/core/diagnostics.hpp"

namespace brougham {

enum class ColorSpace {
    srgb,   // a colour image: RGB decoded from sRGB to linear on load
    linear, // data: values as stored
    mask    // an alpha map (map_d): values as stored; without an alpha channel, alpha = red
};

struct MipLevel {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> texels; // row-major, row 0 at the top, linear RGBA

    const glm::vec4& at(int x, int y) const {
        return texels[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    }
};

class Texture {
public:
    // From linear RGBA texels (row 0 at the top); builds the mip chain. width, height ≥ 1 and
    // texels.size() == width · height, else std::invalid_argument.
    Texture(int width, int height, std::vector<glm::vec4> texels);

    // The fallback for a texture that cannot be used: an 8×8 checker of magenta and black
    // squares, each `cell` texels wide (so it shows at any distance).
    static Texture missing_checker();

    int width() const { return levels_.front().width; }
    int height() const { return levels_.front().height; }
    int level_count() const { return int(levels_.size()); }
    const MipLevel& level(int i) const { return levels_[std::size_t(i)]; }

    // Texel (x, y) of a level, with the integer coordinates wrapped.
    glm::vec4 texel(int level, int x, int y, WrapMode wrap) const;

    // The texel whose cell contains uv, at `level`.
    glm::vec4 sample_nearest(glm::vec2 uv, WrapMode wrap, int level = 0) const;
    // The bilinear blend of the four texel centres around uv, at `level`.
    glm::vec4 sample_bilinear(glm::vec2 uv, WrapMode wrap, int level = 0) const;

    // λ for the screen-space derivatives of uv (per pixel), clamped to [0, level_count − 1].
    float level_of_detail(glm::vec2 duv_dx, glm::vec2 duv_dy) const;
    // Trilinear: bilinear at ⌊λ⌋ and ⌊λ⌋ + 1, blended by λ − ⌊λ⌋.
    glm::vec4 sample_trilinear(glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy,
                               WrapMode wrap) const;

    // Bytes held by all levels (for --stats).
    std::size_t bytes() const;

private:
    std::vector<MipLevel> levels_;
};

// Reads an image with OpenImageIO (PNG, JPEG, TGA, EXR, …) into a Texture: 1 channel → grey,
// 2 → grey + alpha, 3 → RGB, 4+ → RGBA (missing alpha is 1). Colour space srgb decodes RGB
// (8-bit and 16-bit files, whose values are sRGB-encoded; float files such as EXR are already
// linear and are not decoded). Colour space mask copies the first channel into alpha when the
// file has no alpha channel. Throws brougham::Error("<path>: <reason>") when the file is
// missing, not a regular file, unreadable or not an image.
//
// The file is read as every input is (core/file_ledger.hpp, read_input) and decoded from those
// bytes. With `guards` carrying a memory budget, the size the header declares
// (image/image_header.hpp) is charged before any pixel is decoded, with the mip chain
// (texture_bytes); one that does not fit is an Error naming the file and the figures.
Texture load_texture(const std::filesystem::path& path, ColorSpace space);
Texture load_texture(const std::filesystem::path& path, ColorSpace space,
                     const Diagnostics& guards);

// What load_texture may hold at once for a width × height texture of `channels` channels.
std::uint64_t texture_bytes(int width, int height, int channels);

} // namespace brougham
