#pragma once
// A 64-bit FNV-1a hash: small, fast and the same on every platform, for identifying inputs
// (which scene made an output file, frames/frame_render.hpp). Not cryptographic: it tells
// honest inputs apart, it does not resist someone forging a collision.

#include <cstdint>
#include <string_view>

namespace brougham {

inline constexpr std::uint64_t fnv1a64_offset = 0xcbf29ce484222325ull;

// The hash of `bytes`, continuing from `state` (the offset basis to start), so several pieces
// hash as their concatenation.
constexpr std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t state = fnv1a64_offset) {
    for (const char c : bytes) {
        state ^= std::uint8_t(c);
        state *= 0x100000001b3ull;
    }
    return state;
}

} // namespace brougham
