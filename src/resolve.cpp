#include "brougham/resolve.hpp"

#include <algorithm>
#include <limits>

namespace brougham {

double planar_depth(const Camera& camera, float window_z) {
    const double n = camera.near, f = camera.far;
    const double ndc_z = 2.0 * double(window_z) - 1.0;
    if (camera.projection == Projection::orthographic) return 0.5 * (ndc_z * (f - n) + (f + n));
    // Inverts glm::perspective's z row: ndc_z = (f + n)/(f − n) − 2fn / ((f − n)·d).
    return 2.0 * f * n / ((f + n) - ndc_z * (f - n));
}

Image resolve_framebuffer(const Framebuffer& fb, const Camera& camera) {
    Image image;
    image.width = fb.width();
    image.height = fb.height();
    const std::size_t pixels = image.pixel_count();
    image.color.resize(pixels);
    image.coverage.resize(pixels);
    image.depth.resize(pixels);

    const int samples = fb.samples();
    const float inv_samples = 1.0f / float(samples);
    for (std::size_t p = 0; p < pixels; ++p) {
        glm::vec3 sum(0.0f);
        int drawn = 0;
        float nearest = 1.0f;
        for (int s = 0; s < samples; ++s) {
            const std::size_t i = p * std::size_t(samples) + std::size_t(s);
            sum += glm::vec3(fb.colors()[i]);
            if (fb.depths()[i] < 1.0f) ++drawn;
            nearest = std::min(nearest, fb.depths()[i]);
        }
        image.color[p] = samples == 1 ? sum : sum * inv_samples;
        image.coverage[p] = float(drawn) * inv_samples;
        image.depth[p] =
            drawn ? float(planar_depth(camera, nearest)) : std::numeric_limits<float>::infinity();
    }
    const float aspect = float(fb.width()) / float(fb.height());
    image.world_to_camera = camera.camera_from_world();
    image.world_to_ndc = camera.clip_from_world(aspect);
    return image;
}

} // namespace brougham
