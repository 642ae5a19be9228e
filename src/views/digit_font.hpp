#pragma once
// A 3×5 pixel font for the digits and '+', so views can label their legends without a font
// library. Each glyph is five rows of three bits, most significant bit on the left.

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace brougham::views {

inline constexpr int glyph_width = 3, glyph_height = 5;

inline std::array<std::uint8_t, 5> glyph(char c) {
    switch (c) {
    case '0':
        return {7, 5, 5, 5, 7};
    case '1':
        return {2, 6, 2, 2, 7};
    case '2':
        return {7, 1, 7, 4, 7};
    case '3':
        return {7, 1, 7, 1, 7};
    case '4':
        return {5, 5, 7, 1, 1};
    case '5':
        return {7, 4, 7, 1, 7};
    case '6':
        return {7, 4, 7, 5, 7};
    case '7':
        return {7, 1, 1, 1, 1};
    case '8':
        return {7, 5, 7, 5, 7};
    case '9':
        return {7, 5, 7, 1, 7};
    case '+':
        return {0, 2, 7, 2, 0};
    default:
        return {0, 0, 0, 0, 0};
    }
}

// The width in pixels of `text` drawn at `scale` (one glyph column of spacing between glyphs).
inline int text_width(std::string_view text, int scale) {
    return text.empty() ? 0 : int(text.size()) * (glyph_width + 1) * scale - scale;
}

// Draws `text` with its top-left corner at (x, y), clipped to the width × height image.
inline void draw_text(std::string_view text, int x, int y, int scale, glm::vec3 color,
                      std::vector<glm::vec3>& pixels, int width, int height) {
    for (const char c : text) {
        const std::array<std::uint8_t, 5> rows = glyph(c);
        for (int gy = 0; gy < glyph_height * scale; ++gy)
            for (int gx = 0; gx < glyph_width * scale; ++gx) {
                if (!((rows[gy / scale] >> (glyph_width - 1 - gx / scale)) & 1)) continue;
                const int px = x + gx, py = y + gy;
                if (px >= 0 && py >= 0 && px < width && py < height)
                    pixels[std::size_t(py) * std::size_t(width) + std::size_t(px)] = color;
            }
        x += (glyph_width + 1) * scale;
    }
}

} // namespace brougham::views
