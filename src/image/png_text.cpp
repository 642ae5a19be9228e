// PNG text chunks (PNG specification §11.3.4): what stb_image_write cannot write, added to its
// output, and read back from a file without decoding its pixels.
//
// A chunk is length (4 bytes, big-endian, of the data), type (4 ASCII letters), data, and the
// CRC-32 of type and data (zlib's crc32). tEXt data is keyword NUL text, both Latin-1; iTXt
// data is keyword NUL, compression flag, compression method, language tag NUL, translated
// keyword NUL, then UTF-8 text. Keywords here are ASCII; a value that is plain printable ASCII
// goes in tEXt, any other in uncompressed iTXt, so UTF-8 survives as UTF-8. The chunks go right
// after IHDR, where every reader finds them before the image data.
#include <cstdint>
#include <cstring>
#include <string>

#include <zlib.h>

#include "brougham/core/diagnostics.hpp"
#include "image/image_file_formats.hpp"

namespace brougham::formats {

namespace {

constexpr std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

void put_u32(std::vector<std::byte>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(std::byte((v >> shift) & 0xff));
}

std::uint32_t get_u32(std::span<const std::byte> bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | std::uint32_t(bytes[at + i]);
    return v;
}

bool plain_ascii(const std::string& text) {
    for (unsigned char c : text)
        if (c < 0x20 || c > 0x7e) return false;
    return true;
}

std::vector<std::byte> chunk(const char (&type)[5], const std::string& data) {
    std::vector<std::byte> out;
    put_u32(out, std::uint32_t(data.size()));
    std::string typed = std::string(type, 4) + data;
    for (char c : typed) out.push_back(std::byte(c));
    const auto* raw = reinterpret_cast<const Bytef*>(typed.data());
    put_u32(out, std::uint32_t(crc32(crc32(0L, Z_NULL, 0), raw, uInt(typed.size()))));
    return out;
}

std::vector<std::byte> text_chunk(const std::string& keyword, const std::string& value) {
    if (keyword.empty() || keyword.size() > 79 || !plain_ascii(keyword) || keyword.front() == ' ' ||
        keyword.back() == ' ')
        throw Error("PNG text keyword '" + keyword + "' is not 1 to 79 printable ASCII characters");
    if (plain_ascii(value)) return chunk("tEXt", keyword + '\0' + value);
    // iTXt: not compressed (flag 0, method 0), no language tag, no translated keyword.
    return chunk("iTXt", keyword + '\0' + '\0' + '\0' + '\0' + '\0' + value);
}

} // namespace

void insert_text_chunks(std::vector<std::byte>& png, const ImageMetadata& metadata) {
    if (metadata.empty()) return;
    constexpr std::size_t after_ihdr = 8 + 4 + 4 + 13 + 4; // signature, IHDR length+type+data+CRC
    if (png.size() < after_ihdr) throw Error("the PNG is too short to hold IHDR (internal error)");
    std::vector<std::byte> chunks;
    for (const auto& [keyword, value] : metadata) {
        const std::vector<std::byte> c = text_chunk(keyword, value);
        chunks.insert(chunks.end(), c.begin(), c.end());
    }
    png.insert(png.begin() + std::ptrdiff_t(after_ihdr), chunks.begin(), chunks.end());
}

ImageMetadata png_text_chunks(std::span<const std::byte> png) {
    ImageMetadata found;
    if (png.size() < 8 || std::memcmp(png.data(), signature, 8) != 0) return found;
    for (std::size_t at = 8; at + 12 <= png.size();) {
        const std::size_t length = get_u32(png, at);
        if (length > png.size() - at - 12) break; // truncated: what came before stands
        const std::string type(reinterpret_cast<const char*>(png.data() + at + 4), 4);
        const std::string data(reinterpret_cast<const char*>(png.data() + at + 8), length);
        at += 12 + length;
        if (type == "IEND") break;
        const std::size_t nul = data.find('\0');
        if (nul == std::string::npos) continue;
        const std::string keyword = data.substr(0, nul);
        if (type == "tEXt") {
            found.emplace_back(keyword, data.substr(nul + 1));
        } else if (type == "iTXt" && data.size() >= nul + 3 && data[nul + 1] == '\0') {
            // Skip the flags, then the language tag and the translated keyword.
            const std::size_t language_end = data.find('\0', nul + 3);
            const std::size_t translated_end = language_end == std::string::npos
                                                   ? language_end
                                                   : data.find('\0', language_end + 1);
            if (translated_end != std::string::npos)
                found.emplace_back(keyword, data.substr(translated_end + 1));
        }
    }
    return found;
}

} // namespace brougham::formats
