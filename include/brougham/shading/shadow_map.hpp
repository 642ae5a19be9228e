#pragma once
// A shadow map for one directional light: the depth of the nearest caster as the light sees
// it, and the lookup a lit shader makes per fragment (docs/pipeline.md, "Shadow mapping").
//
// The light camera is orthographic and looks along the light's travel direction. Its square
// view and its depth range are fitted to points the caller gives (the world-space corners of
// every object's bounds: every object casts), with two texels of margin on each side so a
// 3×3 filter at the edge of the casters still reads inside the map. The map itself is an
// ordinary 1-sample depth buffer drawn by the frame's own rasterizer: texel (i, j) covers
// [i, i+1) × [j, j+1) in the light's window space (x right, y down, row 0 at the top) and
// holds window depth in [0, 1] of the nearest caster at its centre, 1 where nothing was drawn.
//
// Lookup (visibility): the world point goes through the light's clip_from_world to window
// space exactly as the rasterizer maps a vertex; it is compared with the 3×3 texels around
// the texel it falls in (percentage-closer filtering over texel centres, no interpolation),
// each comparison "lit when point depth − bias ≤ texel depth", so the visibility is k/9.
// Points outside the map (beside it, or beyond its far plane) are lit.
//
// Slope-scaled bias, in world units:  bias = texel · (constant_bias + slope_bias · min(tan θ,
// max_slope)),  θ the angle between the surface normal and the direction to the light. Why:
// a texel holds the depth at its centre, and the filter compares the point with centres up
// to 1.5 texels away in x and in y (1.5·√2 ≈ 2.1 texels along the slope when it runs
// diagonally); over that distance a plane tilted by θ changes depth by up to 2.1 · texel ·
// tan θ, so slope_bias = 2.5 keeps a lit plane from shadowing itself (acne) with margin for
// the 1/256-texel vertex snap. constant_bias = 1 texel covers the float rounding of the
// light's matrices and of the depth planes (orders of magnitude smaller) for surfaces facing
// the light. tan θ is clamped at max_slope = 10 (θ ≈ 84°): towards grazing angles the bias
// would grow without bound and detach shadows from their casters (peter-panning), while
// n·l < 0.1 leaves little light there to be wrong about. A surface facing away from the light
// (n·l ≤ 0) is in its own shadow: visibility 0, without a lookup.
//
// The lookup allocates nothing and calls nothing virtual; it reads 9 floats.

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace brougham {

struct ShadowBias {
    static constexpr float constant_texels = 1.0f; // bias for a surface facing the light
    static constexpr float slope_texels = 2.5f;    // extra bias per unit of tan θ
    static constexpr float max_slope = 10.0f;      // tan θ clamp (θ ≈ 84.3°)
};

// The light's orthographic camera over a size × size map.
struct ShadowCamera {
    glm::mat4 clip_from_world{1.0f}; // orthographic (w = 1), OpenGL clip space
    int size = 0;                    // texels per side
    float texel_size = 0;            // world units per texel side (texels are square)
    float depth_range = 0;           // world units from window depth 0 to window depth 1
};

// The camera looking along `direction` (the light's travel, not zero) whose view holds every
// point of `points` (world space) with two texels of margin, and whose depth range holds them
// with 1 % of margin at each end. Empty when there are no points, when one is not finite, or
// when they span no area as seen from the light (nothing could cast a shadow).
std::optional<ShadowCamera> fit_shadow_camera(glm::vec3 direction,
                                              std::span<const glm::vec3> points, int size);

class ShadowMap {
public:
    // `depths`: size² window depths, row-major from the top row (a 1-sample Framebuffer's
    // depths). Throws std::invalid_argument when the count does not match camera.size.
    ShadowMap(const ShadowCamera& camera, std::vector<float> depths);

    const ShadowCamera& camera() const { return camera_; }
    int size() const { return camera_.size; }
    float depth(int x, int y) const { return depths_[std::size_t(y) * std::size_t(size()) + x]; }

    // How much of the light reaches `world_position`, in [0, 1] (k/9), for a surface whose
    // unit normal makes cosine `n_dot_l` with the direction to the light.
    float visibility(const glm::vec3& world_position, float n_dot_l) const {
        if (!(n_dot_l > 0)) return 0; // facing away: its own shadow
        // To the light's window space, as triangle setup maps a vertex (w = 1: orthographic).
        const glm::vec4 clip = camera_.clip_from_world * glm::vec4(world_position, 1.0f);
        const float half = 0.5f * float(size());
        const float x = clip.x * half + half;
        const float y = half - clip.y * half;
        const float z = clip.z * 0.5f + 0.5f;
        if (!(x >= 0 && y >= 0 && x < float(size()) && y < float(size()) && z <= 1))
            return 1; // outside the map (or not a number): nothing casts onto it
        const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - n_dot_l * n_dot_l));
        const float tan_theta = std::min(sin_theta / n_dot_l, ShadowBias::max_slope);
        const float bias =
            bias_per_texel_ * (ShadowBias::constant_texels + ShadowBias::slope_texels * tan_theta);
        const float reference = z - bias;
        // 3×3 comparisons around the texel the point falls in; texels beyond the edge are lit.
        const int ix = int(x), iy = int(y), n = size();
        int lit = 0;
        for (int ty = iy - 1; ty <= iy + 1; ++ty)
            for (int tx = ix - 1; tx <= ix + 1; ++tx)
                lit += (tx < 0 || ty < 0 || tx >= n || ty >= n || reference <= depth(tx, ty));
        return float(lit) / 9.0f;
    }

private:
    ShadowCamera camera_;
    float bias_per_texel_ = 0; // one texel of world distance in window depth units
    std::vector<float> depths_;
};

} // namespace brougham
