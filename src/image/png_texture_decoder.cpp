// stb_image's PNG decoder, compiled here with every function static to this file and only the
// PNG format, beside image_header.cpp's own copy.
//
// Debian 12 ships stb_image 2.27. Of the memory-safety bugs fixed upstream after it, the one in
// its PNG path is the heap overflow in stbi__convert_16_to_8
// (https://github.com/nothings/stb/issues/1307 and its duplicates), reached when a 16-bit PNG
// is read through the 8-bit API; this file reads a file whose
// IHDR (parsed here, before stb sees the bytes) says 16 bits with stbi_load_16_from_memory, so
// that conversion never runs. The others (JPEG, GIF, PSD, HDR, TGA, PNM decoders) are left out
// by STBI_ONLY_PNG. tests/fuzz/ fuzzes this decoder on its own (fuzz_png_texture).
#include "image/png_texture_decoder.hpp"

#include <climits>
#include <cstdlib>
#include <memory>
#include <string_view>

#include "brougham/core/diagnostics.hpp"
#include "image/big_endian.hpp"

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#define STBI_NO_LINEAR
#define STBI_NO_HDR
#define STBI_ONLY_PNG
// The plugin refuses sides above 65536; so does this decoder.
#define STBI_MAX_DIMENSIONS 65536
#include <stb_image.h>

namespace brougham {

namespace {

struct PngChunks {
    int bit_depth = 0, colour_type = 0;
    bool trns = false, gama = false;
    bool empty_first_idat = false; // the first IDAT chunk holds no bytes
    std::size_t plte_at = 0;       // the PLTE chunk's length field, or 0
    std::uint32_t plte_length = 0;
};

// IHDR and the chunks before the first IDAT; nullopt when `bytes` is not a PNG with an IHDR.
std::optional<PngChunks> png_chunks(std::string_view bytes) {
    if (bytes.size() < 33 || !bytes.starts_with("\x89PNG\r\n\x1a\n") ||
        bytes.substr(12, 4) != "IHDR")
        return std::nullopt;
    PngChunks chunks;
    chunks.bit_depth = static_cast<unsigned char>(bytes[24]);
    chunks.colour_type = static_cast<unsigned char>(bytes[25]);
    std::size_t at = 8;
    while (at + 8 <= bytes.size()) {
        const std::uint32_t length = big_endian32(bytes, at);
        const std::string_view type = bytes.substr(at + 4, 4);
        if (type == "IDAT" || type == "IEND") {
            chunks.empty_first_idat = type == "IDAT" && length == 0;
            break;
        }
        if (type == "tRNS") chunks.trns = true;
        if (type == "gAMA") chunks.gama = true;
        if (type == "PLTE" && !chunks.plte_at) {
            chunks.plte_at = at;
            chunks.plte_length = length;
        }
        if (length > bytes.size() - at - 8) break; // cut short: the decoder says so
        at += std::size_t(length) + 12;
    }
    return chunks;
}

// stb_image's terse failure strings, said the way the rest of brougham says them.
std::string reason_of(const char* stb_reason) {
    const std::string_view r = stb_reason ? stb_reason : "";
    if (r == "outofdata" || r == "no IDAT" || r == "bad zlib header" || r == "bad huffman code" ||
        r == "bad dist" || r == "unexpected end" || r == "read past buffer" ||
        r == "output buffer limit" || r == "not enough pixels")
        return "the PNG is cut short or its compressed pixels are damaged (" + std::string(r) + ")";
    if (r == "too large") return "unsupported size";
    if (r == "outofmem") return "out of memory while decoding";
    if (r.empty()) return "the PNG is damaged or cut short";
    return "corrupt PNG (" + std::string(r) + ")";
}

// `bytes` with its palette padded with black to 256 entries. libpng (the plugin) decodes an
// index past the end of the palette as black, opaque; stb_image would read its own palette
// buffer there, which holds whatever was on the stack. stb_image skips chunk CRCs, so the
// grown chunk needs none. Empty when the PLTE chunk is missing or malformed: stb_image then
// refuses the file itself.
std::string with_full_palette(const std::string& bytes, const PngChunks& chunks) {
    const std::uint32_t n = chunks.plte_length;
    // The chunk's 12 bytes of length, type and CRC and its entries must all be in the file
    // (checked without unsigned wrap-around: a file may end inside the chunk).
    if (!chunks.plte_at || n % 3 != 0 || n > 768 || chunks.plte_at + 12 > bytes.size() ||
        n > bytes.size() - chunks.plte_at - 12)
        return {};
    std::string out = bytes.substr(0, chunks.plte_at);
    for (const int shift : {24, 16, 8, 0}) out += char((768u >> shift) & 0xff);
    out += bytes.substr(chunks.plte_at + 4, 4 + std::size_t(n)); // "PLTE" and its entries
    out.append(768 - n, '\0');
    out += bytes.substr(chunks.plte_at + 8 + n); // the CRC, unread, and the rest
    return out;
}

struct StbFree {
    void operator()(void* p) const { stbi_image_free(p); }
};

// OpenImageIO's PNG alpha association without gamma: each colour channel c·a / max, truncated.
template <class T>
void associate_alpha(T* data, std::size_t pixels, int channels, unsigned max) {
    const int alpha = channels - 1;
    for (std::size_t p = 0; p < pixels; ++p, data += channels)
        for (int c = 0; c < alpha; ++c)
            data[c] = T((unsigned(data[c]) * unsigned(data[alpha])) / max);
}

} // namespace

std::optional<oiio_plugin::TexturePixels> decode_png_texture(const std::string& bytes,
                                                             const std::filesystem::path& path,
                                                             std::uint64_t max_bytes) {
    const std::optional<PngChunks> chunks = png_chunks(bytes);
    if (!chunks || bytes.size() > std::size_t(INT_MAX)) return std::nullopt;
    const bool has_alpha = chunks->colour_type == 4 || chunks->colour_type == 6 || chunks->trns;
    // stb_image 2.27 copies a first IDAT of no bytes through its still-null buffer
    // (memcpy(NULL, …, 0): undefined behaviour, which fuzz_png_texture found); libpng, in the
    // plugin, reads such a file.
    if (chunks->empty_first_idat) return std::nullopt;
    if (has_alpha && chunks->gama) return std::nullopt;

    const FileLoc where{path.string()};
    const std::string padded = chunks->colour_type == 3 ? with_full_palette(bytes, *chunks) : "";
    const std::string& file = padded.empty() ? bytes : padded;
    if (file.size() > std::size_t(INT_MAX)) return std::nullopt;
    const auto* data = reinterpret_cast<const stbi_uc*>(file.data());
    const int size = int(file.size());
    oiio_plugin::TexturePixels pixels;
    if (!stbi_info_from_memory(data, size, &pixels.width, &pixels.height, &pixels.channels))
        throw Error(where, "cannot read texture: " + reason_of(stbi_failure_reason()));
    oiio_plugin::check_texture_budget(where, pixels.width, pixels.height, pixels.channels,
                                      bytes.size(), max_bytes);

    // The channels as decoded: a tRNS chunk adds alpha to a gray or RGB file after the header.
    const std::size_t count = std::size_t(pixels.width) * std::size_t(pixels.height);
    int w = 0, h = 0, n = 0;
    auto decoded_as = [&](int channels) {
        if (w != pixels.width || h != pixels.height || channels < 1 || channels > 4)
            throw Error(where, "cannot read texture: corrupt PNG (its header and pixels disagree)");
        pixels.channels = channels;
        return count * std::size_t(channels);
    };
    if (chunks->bit_depth == 16) {
        const std::unique_ptr<stbi_us, StbFree> decoded(
            stbi_load_16_from_memory(data, size, &w, &h, &n, 0));
        if (!decoded)
            throw Error(where, "cannot read texture: " + reason_of(stbi_failure_reason()));
        const std::size_t values = decoded_as(n);
        if (has_alpha) associate_alpha(decoded.get(), count, n, 65535);
        pixels.values.resize(values);
        for (std::size_t i = 0; i < values; ++i)
            pixels.values[i] = float(decoded.get()[i]) * (1.0f / 65535.0f);
    } else {
        const std::unique_ptr<stbi_uc, StbFree> decoded(
            stbi_load_from_memory(data, size, &w, &h, &n, 0));
        if (!decoded)
            throw Error(where, "cannot read texture: " + reason_of(stbi_failure_reason()));
        const std::size_t values = decoded_as(n);
        if (has_alpha) associate_alpha(decoded.get(), count, n, 255);
        pixels.is_8bit = true;
        pixels.codes.assign(decoded.get(), decoded.get() + values);
    }
    return pixels;
}

} // namespace brougham
