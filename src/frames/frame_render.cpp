#include "brougham/frames/frame_render.hpp"

#include "brougham/raster/resolve.hpp"
#include "brougham/scene/animation.hpp"

namespace brougham {

Scene draw_frame(View view, const Scene& scene, const SceneAssets& assets, SceneRenderer& renderer,
                 int frame, Framebuffer& fb, raster::DrawStats& stats) {
    Scene posed = scene_at_frame(scene, frame);
    render_view(view, posed, assets, renderer, fb, stats);
    return posed;
}

Scene draw_frame(View view, const Scene& scene, const SceneAssets& assets,
                 const RenderSettings& settings, int frame, Framebuffer& fb,
                 raster::DrawStats& stats) {
    SceneRenderer renderer(settings);
    return draw_frame(view, scene, assets, renderer, frame, fb, stats);
}

void resolve_frame(const Framebuffer& fb, const Scene& posed, Image& image, int threads) {
    resolve_framebuffer(fb, posed.camera, image, threads);
    image.exposure = posed.image.exposure;
    image.scene_path = posed.file.string();
}

} // namespace brougham
