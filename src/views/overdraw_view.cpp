// The overdraw views: the framebuffer's fragment counts as bytes, or in false colour.
#include "brougham/views/overdraw_view.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "views/digit_font.hpp"

namespace brougham {

std::vector<std::uint8_t> overdraw_view(const Framebuffer& fb) {
    std::vector<std::uint8_t> counts(fb.overdraw().size());
    std::transform(fb.overdraw().begin(), fb.overdraw().end(), counts.begin(),
                   [](std::uint32_t c) { return std::uint8_t(std::min<std::uint32_t>(c, 255)); });
    return counts;
}

glm::vec3 overdraw_heat_color(std::uint32_t count) {
    // Distinct steps rather than a smooth ramp, so a count can be read off the legend exactly.
    static constexpr std::array<glm::vec3, heat_levels> palette{{
        {0.0f, 0.0f, 0.0f}, // 0: nothing drawn
        {0.0f, 0.0f, 0.6f}, // 1: the ideal for an opaque scene
        {0.0f, 0.4f, 1.0f}, // 2
        {0.0f, 0.8f, 0.8f}, // 3
        {0.0f, 0.7f, 0.0f}, // 4
        {0.6f, 0.9f, 0.0f}, // 5
        {1.0f, 0.9f, 0.0f}, // 6
        {1.0f, 0.5f, 0.0f}, // 7
        {0.9f, 0.0f, 0.0f}, // 8
        {1.0f, 1.0f, 1.0f}, // 9 and more
    }};
    return palette[std::min<std::uint32_t>(count, heat_levels - 1)];
}

ViewImage overdraw_heat_view(const Framebuffer& fb) {
    ViewImage out{fb.width(), fb.height() + heat_legend_height, {}};
    out.pixels.resize(std::size_t(out.width) * std::size_t(out.height));
    for (std::size_t i = 0; i < fb.overdraw().size(); ++i)
        out.pixels[i] = overdraw_heat_color(fb.overdraw()[i]);

    // The legend: one cell per level, labelled with its count where the label fits.
    for (int k = 0; k < heat_levels; ++k) {
        const int x0 = k * out.width / heat_levels, x1 = (k + 1) * out.width / heat_levels;
        const glm::vec3 swatch = overdraw_heat_color(std::uint32_t(k));
        for (int y = fb.height(); y < out.height; ++y)
            for (int x = x0; x < x1; ++x)
                out.pixels[std::size_t(y) * std::size_t(out.width) + std::size_t(x)] = swatch;
        const std::string label =
            k == heat_levels - 1 ? std::to_string(k) + "+" : std::to_string(k);
        const int scale = 2, w = views::text_width(label, scale);
        if (w + 4 > x1 - x0) continue;
        const float luma = 0.3f * swatch.r + 0.6f * swatch.g + 0.1f * swatch.b;
        views::draw_text(label, x0 + (x1 - x0 - w) / 2, fb.height() + 3, scale,
                         luma > 0.5f ? glm::vec3(0.0f) : glm::vec3(1.0f), out.pixels, out.width,
                         out.height);
    }
    return out;
}

} // namespace brougham
