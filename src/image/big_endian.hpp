#pragma once
// The unsigned 32-bit big-endian number at bytes[at, at + 4): how PNG writes its chunk lengths,
// widths and heights. The caller has checked that the four bytes are there.

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace brougham {

inline std::uint32_t big_endian32(std::string_view bytes, std::size_t at) {
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i)
        value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
    return value;
}

} // namespace brougham
