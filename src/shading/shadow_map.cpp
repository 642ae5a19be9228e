#include "brougham/shading/shadow_map.hpp"

#include <cmath>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace brougham {

namespace {

// Texels of margin on each side of the fitted view (the 3×3 filter reaches one texel out).
constexpr int margin_texels = 2;
// Fraction of the depth extent added before the nearest and after the farthest point, so no
// caster lies exactly on a clip plane.
constexpr float depth_margin = 0.01f;

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace

std::optional<ShadowCamera> fit_shadow_camera(glm::vec3 direction,
                                              std::span<const glm::vec3> points, int size) {
    if (points.empty() || size <= 2 * margin_texels || !finite(direction) ||
        !(glm::length(direction) > 0))
        return std::nullopt;
    // The light's view: from the origin along the travel direction, up any world axis that is
    // not close to parallel to it (which one only turns the map about the light's axis).
    const glm::vec3 forward = glm::normalize(direction);
    const glm::vec3 up = std::abs(forward.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, -1);
    const glm::mat4 light_from_world = glm::lookAt(glm::vec3(0), forward, up);

    // Bounds of the points in the light's view space (it looks down its −Z).
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : points) {
        if (!finite(p)) return std::nullopt;
        const glm::vec3 q(light_from_world * glm::vec4(p, 1.0f));
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }

    // A square view (square texels, an isotropic filter) with the margin outside the points.
    const float extent = std::max(hi.x - lo.x, hi.y - lo.y);
    const float half = 0.5f * extent * float(size) / float(size - 2 * margin_texels);
    if (!(half > 0) || !std::isfinite(half)) return std::nullopt;
    const float cx = 0.5f * (lo.x + hi.x), cy = 0.5f * (lo.y + hi.y);
    // Depth: view-space z from −hi.z (nearest) to −lo.z (farthest). A flat set of points
    // facing the light has no depth extent; the margin then comes from the view's width.
    const float margin = depth_margin * std::max(hi.z - lo.z, 2 * half);
    const float near = -hi.z - margin, far = -lo.z + margin;

    ShadowCamera camera;
    camera.clip_from_world =
        glm::ortho(cx - half, cx + half, cy - half, cy + half, near, far) * light_from_world;
    camera.size = size;
    camera.texel_size = 2 * half / float(size);
    camera.depth_range = far - near;
    return camera;
}

ShadowMap::ShadowMap(const ShadowCamera& camera, std::vector<float> depths)
    : camera_(camera)
    , bias_per_texel_(camera.texel_size / camera.depth_range)
    , depths_(std::move(depths)) {
    if (camera.size <= 0 || depths_.size() != std::size_t(camera.size) * std::size_t(camera.size))
        throw std::invalid_argument("shadow map depths do not match its size");
}

} // namespace brougham
